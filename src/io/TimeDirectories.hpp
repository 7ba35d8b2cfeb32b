// SPDX-License-Identifier: Apache-2.0
#pragma once
// Time directories and the <caseName>.pvd collection.
//
// A time directory appears whole or not at all: the files are written under a hidden temporary
// name in the case directory and renamed into place. The .pvd is rebuilt from the time
// directories present after every write, in time order, and is itself replaced by a rename.

#include "io/ParticleFile.hpp"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sluice::io {

/// The case name OpenFOAM would use: the case directory's own name.
std::string caseName(const std::filesystem::path& caseDir);

/// <caseDir>/<caseName>.pvd
std::filesystem::path pvdPath(const std::filesystem::path& caseDir);

/// Writes <caseDir>/<timeName(time)>/particles.vtp atomically (replacing an existing time
/// directory of that name), then rewrites the .pvd. Returns the time directory.
template <int Dim>
std::filesystem::path writeTimeDirectory(const std::filesystem::path& caseDir, double time,
                                         const particles::ParticleSet<Dim>& set,
                                         double particleSpacing, const Extras& extras = {});

/// The two halves of writeTimeDirectory, for a parallel run whose ranks write their pieces
/// into one directory: stagingDirectory() makes the hidden, empty <caseDir>/.<time>.tmp-<tag>
/// (tag: the same on every rank); once it is complete, publishTimeDirectory() lists it in the
/// .pvd and renames it into place, as writeTimeDirectory does. Failures are OutputErrors.
std::filesystem::path stagingDirectory(const std::filesystem::path& caseDir, double time,
                                       const std::string& tag);
std::filesystem::path publishTimeDirectory(const std::filesystem::path& caseDir,
                                           const std::filesystem::path& staging, double time);

/// Rewrites <caseName>.pvd to list every time directory of the case: its particles.vtp as
/// part 0, and each surface of geometryDir (in name order) as parts 1, 2, ... at every time.
void writePvd(const std::filesystem::path& caseDir);

/// Removes what a killed writer left: hidden staging directories of time directories
/// (.<time>.tmp-<pid>) and staging copies of the .pvd. A solver does this when it starts.
void removeStaleStaging(const std::filesystem::path& caseDir);

/// <caseDir>/postProcessing/geometry: the surfaces particleGen placed.
std::filesystem::path geometryDir(const std::filesystem::path& caseDir);

/// Replaces the contents of geometryDir with `surfaces` (<name>.vtp each, written atomically);
/// returns the files written.
std::vector<std::filesystem::path>
writeGeometry(const std::filesystem::path& caseDir,
              const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>>& surfaces);

/// One entry of a .pvd collection (its part 0: the particles).
struct PvdEntry {
    double time = 0.0;
    std::string file; ///< relative to the .pvd's directory
};

/// Reads a .pvd with VTK's XML parser.
std::vector<PvdEntry> readPvd(const std::filesystem::path& pvdFile);

extern template std::filesystem::path writeTimeDirectory<2>(const std::filesystem::path&, double,
                                                            const particles::ParticleSet<2>&,
                                                            double, const Extras&);
extern template std::filesystem::path writeTimeDirectory<3>(const std::filesystem::path&, double,
                                                            const particles::ParticleSet<3>&,
                                                            double, const Extras&);

} // namespace sluice::io
