// SPDX-License-Identifier: Apache-2.0
#include "CaseSetup.hpp"

#include "core/Dictionary.hpp"
#include "core/Log.hpp"
#include "core/Memory.hpp"
#include "core/Strings.hpp"
#include "core/Time.hpp"
#include "kernels/Kernels.hpp"
#include "solvers/common/Diagnostics.hpp"

#include <limits>

namespace sluice::solvers {

namespace fs = std::filesystem;

void failAtKey(const io::SphDict& sph, const std::string& section, const std::string& key,
               const std::string& message) {
    sph.section(section).failWith(key, message);
}

void warnUnusedSections(const io::SphDict& sph, const std::vector<std::string>& sections,
                        const std::string& solver) {
    if (!sph.dictionary) {
        return;
    }
    for (const auto& section : sections) {
        if (sph.dictionary->has(section)) {
            core::warning(sph.file + ":" + std::to_string(sph.dictionary->line(section)) +
                          ": key '" + section + "' is ignored: " + solver + " does not use it");
        }
    }
}

fs::path startFile(const fs::path& caseDir, const io::SphDict& sph) {
    if (sph.time.startFrom == "latestTime") {
        if (const auto latest = core::latestTime(caseDir)) {
            return core::particleFile(latest->path);
        }
    }
    return core::particleFile(caseDir / "0");
}

io::SphDict readSolverDict(const fs::path& caseDir, const std::string& solver) {
    const fs::path file = caseDir / "system" / "sphDict";
    io::SphDict sph = io::readSphDict(file);
    if (sph.solver != solver) {
        sph.dictionary->failWith("solver", "this case is for the " + sph.solver + " solver; run " +
                                               sph.solver +
                                               "Solver on it (or set solver: " + solver + ")");
    }
    return sph;
}

namespace {

/// A run starting at `start` in a case that holds later time directories (an earlier run's)
/// would list them in its .pvd beside its own, and overwrite only some: refused, saying how to
/// clear them or to continue that run instead.
void refuseLaterResults(const fs::path& caseDir, const io::SphDict& sph, double start,
                        const fs::path& startFile) {
    std::vector<std::string> later;
    for (const auto& t : core::timeDirectories(caseDir)) {
        // The start's own directory is named by its time to 6 significant digits, which may
        // read as later than the time its file records.
        if (t.value > start && !fs::equivalent(t.path, startFile.parent_path())) {
            later.push_back(t.name);
        }
    }
    if (later.empty()) {
        return;
    }
    const auto time = sph.section("time");
    throw core::InputError(
        sph.file, time.line(time.has("startFrom") ? "startFrom" : ""), "time.startFrom",
        "the case holds " + std::to_string(later.size()) + " time director" +
            (later.size() == 1 ? "y" : "ies") + " after the start time " +
            core::formatNumber(start) + " s (" + later.front() +
            (later.size() > 1 ? " ... " + later.back() : "") +
            ") from an earlier run, which a run from " + core::formatNumber(start) +
            " s would mix with its own: continue that run with startFrom: latestTime, or remove "
            "them (./Allclean in a tutorial; nothing is removed for you)");
}

/// system/sphDict's `domain` must hold the fluid of the start time, and each periodic
/// direction must be at least 3 kernel support radii long (the neighbour search's minimum
/// image).
template <int Dim>
void checkDomain(const CaseData<Dim>& c) {
    if (!c.sph.domain) {
        return;
    }
    const auto& d = *c.sph.domain;
    const auto domain = c.sph.section("domain");
    const double support = c.sph.kernel.smoothingLengthRatio * c.particleSpacing *
                           kernels::supportFactor(c.sph.kernel.type);
    for (int k = 0; k < Dim; ++k) {
        if (d.periodic[k] && d.max[k] - d.min[k] < 3.0 * support) {
            domain.failWith("max", "a periodic direction must be at least 3 kernel support radii "
                                   "long (" +
                                       core::formatNumber(3.0 * support) + " m here), found " +
                                       core::formatNumber(d.max[k] - d.min[k]) + " m");
        }
    }
    const auto& set = c.start.particles;
    std::size_t outside = 0, first = 0;
    for (std::size_t i = 0; i < set.size(); ++i) {
        bool in = true;
        for (int k = 0; k < Dim; ++k) {
            in = in && set.position[i][k] >= d.min[k] && set.position[i][k] <= d.max[k];
        }
        if (set.kindOf(i) == particles::Kind::fluid && !in) {
            first = outside++ == 0 ? i : first;
        }
    }
    if (outside > 0) {
        std::string where;
        for (int k = 0; k < Dim; ++k) {
            where += (k ? ", " : "") + core::formatNumber(set.position[first][k]);
        }
        domain.failWith("max", "the domain leaves out " + std::to_string(outside) +
                                   " fluid particles of " + c.startFile.string() +
                                   ", the first (id " + std::to_string(set.id[first]) + ") at (" +
                                   where + ") m; domain.min " + domain.found("min") + ", max " +
                                   domain.found("max"));
    }
}

/// The sound speed: from the restart file (so a restart continues exactly), a number, or auto
/// (io::autoSoundSpeed from the fluid's height and speed), with the reason for the log.
template <int Dim>
void settleSoundSpeed(CaseData<Dim>& c) {
    const auto& set = c.start.particles;
    double maxSpeed = 0.0;
    std::size_t fluidCount = 0;
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (set.kindOf(i) == particles::Kind::fluid) {
            ++fluidCount;
            maxSpeed = std::max(maxSpeed, set.velocity[i].norm());
        }
    }
    if (fluidCount == 0) {
        throw core::InputError(c.startFile.string(), 0, "", "the particles hold no fluid (kind 0)");
    }
    const auto estimate = [&] {
        const Eigen::Matrix<double, Dim, 1> g = c.fluid.gravity.template head<Dim>();
        return io::autoSoundSpeed(c.fluid, fluidHeight(set, g, c.particleSpacing), maxSpeed);
    };
    if (const auto it = c.start.extras.fieldValues.find("soundSpeed");
        it != c.start.extras.fieldValues.end() && c.restarted) {
        c.soundSpeed = it->second;
        c.soundSpeedReason = "as recorded in " + c.startFile.string();
    } else if (c.fluid.soundSpeed) {
        c.soundSpeed = *c.fluid.soundSpeed;
        c.soundSpeedReason = "from " + c.fluid.file;
        const bool canEstimate =
            c.fluid.gravity.norm() > 0.0 || maxSpeed > 0.0 || c.fluid.referenceVelocity;
        if (canEstimate && c.soundSpeed < estimate().value) {
            const auto e = estimate();
            core::warning(c.fluid.file + ":" + std::to_string(c.fluid.soundSpeedLine) +
                          ": soundSpeed " + core::formatNumber(c.soundSpeed) +
                          " m/s is below the auto estimate " + core::formatNumber(e.value) +
                          " m/s (" + e.reason + "); the Mach number may exceed 0.1");
        }
    } else {
        const auto e = estimate();
        c.soundSpeed = e.value;
        c.soundSpeedReason = "auto: " + e.reason;
    }
}

} // namespace

template <int Dim>
CaseData<Dim> loadCase(const fs::path& caseDir, const io::SphDict& sph, const SetupMode& mode) {
    CaseData<Dim> c;
    c.caseDir = caseDir;
    c.sph = sph;
    c.fluid = io::readFluidProperties(caseDir / "constant" / "fluidProperties", sph.dimensions);
    c.checkOnly = mode.checkOnly;
    c.parallel = mode.parallel;
    c.postProcess = mode.postProcess;
    const bool run = mode.startFile.empty();

    c.startFile = run ? startFile(caseDir, sph) : mode.startFile;
    c.start = io::readParticleFile<Dim>(c.startFile);
    c.restarted = c.start.time > 0.0;
    if (run) {
        refuseLaterResults(caseDir, sph, c.start.time, c.startFile);
    }
    // The solvers hold about 850 bytes per particle (checkCase's figure for the 3D tutorials;
    // IISPH somewhat more): a particle file beyond the machine is refused before the set-up.
    if (const std::string why =
            core::exceedsMemory(static_cast<double>(c.start.particles.size()), 1000.0, "particles");
        !why.empty()) {
        throw core::InputError(c.startFile.string(), 0, "",
                               "a run of its " + std::to_string(c.start.particles.size()) +
                                   " particles " + why);
    }
    if (run && c.start.time >= sph.time.endTime) {
        throw core::InputError(sph.file, 0, "time.endTime",
                               "the start time " + core::formatNumber(c.start.time) + " s (" +
                                   c.startFile.string() + ") is not before endTime " +
                                   core::formatNumber(sph.time.endTime) + " s");
    }

    if (sph.particleSpacing) {
        c.particleSpacing = *sph.particleSpacing;
    } else if (c.start.particleSpacing && *c.start.particleSpacing > 0.0) {
        c.particleSpacing = *c.start.particleSpacing;
    } else {
        throw core::InputError(sph.file, 0, "particleSpacing",
                               c.startFile.string() +
                                   " records no particleSpacing; give particleSpacing in sphDict");
    }

    checkDomain(c);
    settleSoundSpeed(c);
    return c;
}

template CaseData<2> loadCase<2>(const fs::path&, const io::SphDict&, const SetupMode&);
template CaseData<3> loadCase<3>(const fs::path&, const io::SphDict&, const SetupMode&);

} // namespace sluice::solvers
