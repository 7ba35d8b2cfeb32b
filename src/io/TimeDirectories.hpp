// SPDX-License-Identifier: Apache-2.0
#pragma once
// Time directories and the <caseName>.pvd collection.
//
// A time directory appears whole or not at all: the files are written under a hidden temporary
// name in the case directory and renamed into place. The .pvd is rebuilt from the time
// directories present after every write, in time order, and is itself replaced by a rename.

#include "io/ParticleFile.hpp"

#include <filesystem>
#include <string>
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

/// Rewrites <caseName>.pvd to list every time directory of the case.
void writePvd(const std::filesystem::path& caseDir);

/// One entry of a .pvd collection.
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
