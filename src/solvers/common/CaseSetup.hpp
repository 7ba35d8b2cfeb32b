#pragma once
// CaseSetup: reads what every solver needs from a case directory — system/sphDict (refusing
// another solver's case), constant/fluidProperties, and the particles of the start time (0/,
// or the newest time directory with startFrom: latestTime) — and settles the sound speed and
// the particle spacing, with the reasons for the log.

#include "io/FluidProperties.hpp"
#include "io/ParticleFile.hpp"
#include "io/SphDict.hpp"

#include <filesystem>
#include <string>

namespace sluice::solvers {

/// Reads system/sphDict and refuses a case written for another solver.
io::SphDict readSolverDict(const std::filesystem::path& caseDir, const std::string& solver);

template <int Dim>
struct CaseData {
    std::filesystem::path caseDir;
    io::SphDict sph;
    io::FluidProperties fluid;
    io::ParticleFile<Dim> start; ///< particles, time and extras of the start time
    std::filesystem::path startFile;
    double particleSpacing = 0.0; ///< dx [m]
    double soundSpeed = 0.0;      ///< c0 [m/s]
    std::string soundSpeedReason; ///< for the log
    bool restarted = false;       ///< started from a time directory other than 0/ at t = 0
};

template <int Dim>
CaseData<Dim> loadCase(const std::filesystem::path& caseDir, const io::SphDict& sph);

extern template CaseData<2> loadCase<2>(const std::filesystem::path&, const io::SphDict&);
extern template CaseData<3> loadCase<3>(const std::filesystem::path&, const io::SphDict&);

} // namespace sluice::solvers
