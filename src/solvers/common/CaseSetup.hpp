// SPDX-License-Identifier: Apache-2.0
#pragma once
// CaseSetup: reads what every solver needs from a case directory — system/sphDict (refusing
// another solver's case), constant/fluidProperties, and the particles of the start time (0/,
// or the newest time directory with startFrom: latestTime) — and settles the sound speed and
// the particle spacing, with the reasons for the log.

#include "io/FluidProperties.hpp"
#include "io/ParticleFile.hpp"
#include "io/SphDict.hpp"
#include "models/viscosity/ViscosityModels.hpp"
#include "particles/NeighbourSearch.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sluice::solvers {

/// An InputError at `section.key` of system/sphDict, with the key's line (kept since reading).
[[noreturn]] void failAtKey(const io::SphDict& sph, const std::string& section,
                            const std::string& key, const std::string& message);

/// The periodic domain of system/sphDict's `domain`, if it has one.
template <int Dim>
std::optional<particles::PeriodicDomain<Dim>> periodicDomain(const io::SphDict& sph) {
    if (!sph.domain) {
        return std::nullopt;
    }
    particles::PeriodicDomain<Dim> d;
    d.min = sph.domain->min.template head<Dim>();
    d.max = sph.domain->max.template head<Dim>();
    for (int k = 0; k < Dim; ++k) {
        d.periodic[k] = sph.domain->periodic[k];
    }
    return d;
}

/// The Verlet skin [m] of the solvers' neighbour lists: neighbourSearch.skin (or the solver's
/// `solverDefault`) times the kernel's support radius, less where a periodic period would then
/// hold fewer than 3 listing radii (particles::NeighbourSearch), and 0 for an ARKODE
/// integrator, which lists at every stage.
template <int Dim>
double verletSkin(const io::SphDict& sph, double supportRadius, double solverDefault) {
    if (sph.integrator.type == "arkode") {
        return 0.0;
    }
    double skin = sph.neighbourSearch.skin.value_or(solverDefault) * supportRadius;
    if (const auto d = periodicDomain<Dim>(sph)) {
        for (int k = 0; k < Dim; ++k) {
            if (d->periodic[k]) {
                skin = std::min(skin, (d->max[k] - d->min[k]) / 3.0 - supportRadius);
            }
        }
    }
    return std::max(skin, 0.0);
}

/// A warning for each of `sections` that system/sphDict has and `solver` does not read
/// ("system/sphDict:12: key 'equationOfState' is ignored: iisph does not use it").
void warnUnusedSections(const io::SphDict& sph, const std::vector<std::string>& sections,
                        const std::string& solver);

/// The particle file a run starts from: 0/particles.vtp, or with startFrom: latestTime that of
/// the newest time directory.
std::filesystem::path startFile(const std::filesystem::path& caseDir, const io::SphDict& sph);

/// Reads system/sphDict and refuses a case written for another solver.
io::SphDict readSolverDict(const std::filesystem::path& caseDir, const std::string& solver);

/// postProcess: a solver set up on one written time to evaluate one function object there.
struct PostProcessing {
    std::string function;   ///< the name under `functions:` of system/sphDict
    double firstTime = 0.0; ///< the output goes to postProcessing/<function>/<firstTime>/
    bool append = false;    ///< false at the first time processed: that directory anew
};

/// How a solver is set up beyond its case: for a run (the defaults), for checkCase
/// (checkOnly), or for postProcess (the state of one time directory, nothing written but the
/// one function object's rows).
struct SetupMode {
    bool checkOnly = false;                    ///< set up and check, write nothing
    std::filesystem::path startFile;           ///< empty: startFile(caseDir, sph)
    std::optional<PostProcessing> postProcess; ///< with startFile and checkOnly
    bool parallel = false; ///< -parallel: on MPI's ranks (ParallelParticles.hpp)
};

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
    bool checkOnly = false;       ///< checkCase: set up and check, write nothing
    std::optional<PostProcessing> postProcess; ///< postProcess: evaluate this at the start
    bool parallel = false;                     ///< -parallel
};

/// The viscosity model of the case (models/viscosity/ViscosityModels.hpp), for a solver whose
/// kernel is W.
template <int Dim, class Kernel>
models::ViscosityModel createViscosity(const CaseData<Dim>& data, const Kernel& W) {
    models::ViscosityContext c;
    c.mu = data.fluid.dynamicViscosity();
    c.nu = data.fluid.kinematicViscosity;
    c.rho0 = data.fluid.density;
    c.dx = data.particleSpacing;
    c.eta2 = data.sph.viscosity.minimumDistanceFactor * c.dx * c.dx;
    c.h = W.h();
    c.soundSpeed = data.soundSpeed;
    return models::createViscosity<Dim>(data.sph.section("viscosity"), c, W);
}

/// The case, its start particles from `mode.startFile` when given (postProcess: any written
/// time, where a run's start must precede endTime and later time directories are refused).
template <int Dim>
CaseData<Dim> loadCase(const std::filesystem::path& caseDir, const io::SphDict& sph,
                       const SetupMode& mode = {});

extern template CaseData<2> loadCase<2>(const std::filesystem::path&, const io::SphDict&,
                                        const SetupMode&);
extern template CaseData<3> loadCase<3>(const std::filesystem::path&, const io::SphDict&,
                                        const SetupMode&);

} // namespace sluice::solvers
