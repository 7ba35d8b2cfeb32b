// SPDX-License-Identifier: Apache-2.0
// checkCase: will this case run? Like OpenFOAM's checkMesh, the quick answer before a long run.
// It sets the case up exactly as its solver does (solvers/common/createSolver.hpp, checkOnly:
// every dictionary, model, particle, wall and function-object check the solver makes, with the
// same messages) and stops before the first step, having written nothing. Then it reports what
// the solver's set-up found: the particles, the time step each criterion gives at the start
// and which one limits it, the number of steps to endTime at that step, the memory the set-up
// holds, and a warning where the wall layers are thinner than the kernel support.

#include "core/Application.hpp"
#include "core/Log.hpp"
#include "core/Strings.hpp"
#include "core/Time.hpp"
#include "generation/ParticleGenerator.hpp"
#include "io/ParticleFile.hpp"
#include "io/SphDict.hpp"
#include "kernels/Kernels.hpp"
#include "particles/NeighbourSearch.hpp"
#include "solvers/common/CaseSetup.hpp"
#include "solvers/iisph/IisphSolver.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>

using namespace sluice;

namespace {

template <int Dim>
using VecD = Eigen::Matrix<double, Dim, 1>;

template <int Dim>
std::string point(const VecD<Dim>& x) {
    std::string s = "(";
    for (int k = 0; k < Dim; ++k) {
        s += (k ? ", " : "") + core::formatNumber(x[k]);
    }
    return s + ")";
}

/// How deep the wall is behind the fluid particles next to it: for each fluid particle whose
/// nearest wall particle is within 1.01 dx, the distance from its centre along the direction
/// of that wall particle to the far side of the wall (the last wall particle within dx/2 of
/// that line, plus dx/2). Where it is less than the kernel support, the fluid particle's
/// kernel reaches past the wall into nothing.
struct WallCover {
    std::size_t nextToWalls = 0; ///< fluid particles within 1.01 dx of a wall particle
    std::size_t short_ = 0;      ///< of those, with a wall thinner than the support
    double thinnest = std::numeric_limits<double>::max(); ///< [m]
    VecD<3> where = VecD<3>::Zero();
};

template <int Dim>
WallCover wallCover(const particles::ParticleSet<Dim>& set, double dx, double support,
                    const std::optional<particles::PeriodicDomain<Dim>>& domain) {
    particles::NeighbourSearch<Dim> search(support + dx, domain);
    search.build(set.position);
    WallCover cover;
    for (std::size_t a = 0; a < set.size(); ++a) {
        if (set.kindOf(a) != particles::Kind::fluid) {
            continue;
        }
        const VecD<Dim> xa = set.position[a];
        double nearest2 = std::numeric_limits<double>::max();
        VecD<Dim> toWall = VecD<Dim>::Zero();
        search.forEachNeighbourOf(xa, set.position, [&](std::size_t w) {
            const VecD<Dim> r = search.separation(set.position[w], xa);
            if (set.kindOf(w) != particles::Kind::fluid && r.squaredNorm() < nearest2) {
                nearest2 = r.squaredNorm();
                toWall = r;
            }
        });
        if (nearest2 > 1.01 * 1.01 * dx * dx) {
            continue;
        }
        ++cover.nextToWalls;
        const VecD<Dim> n = toWall.normalized();
        double depth = 0.0;
        search.forEachNeighbourOf(xa, set.position, [&](std::size_t w) {
            if (set.kindOf(w) == particles::Kind::fluid) {
                return;
            }
            const VecD<Dim> r = search.separation(set.position[w], xa);
            const double along = r.dot(n);
            if ((r - along * n).norm() < 0.5 * dx) {
                depth = std::max(depth, along + 0.5 * dx);
            }
        });
        if (depth < support * (1.0 - 1e-9)) {
            ++cover.short_;
        }
        if (depth < cover.thinnest) {
            cover.thinnest = depth;
            cover.where.setZero();
            cover.where.template head<Dim>() = xa;
        }
    }
    return cover;
}

/// The resident memory of this process [bytes], or 0 where /proc has none.
double residentBytes() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("VmRSS:", 0) == 0) {
            return 1024.0 * std::stod(line.substr(6));
        }
    }
    return 0.0;
}

/// Each region's particles (by the id ranges the particle file records): count, volume (count
/// dx^d) against its shape's (a surface's enclosed volume, from system/particleDict), bounding
/// box, and the faces of its box that the lattice moved (particleGen says the same).
template <int Dim>
void reportRegions(const io::ParticleFile<Dim>& start, const std::filesystem::path& particleDict,
                   double dx) {
    std::vector<generation::RegionSummary> shapes;
    if (std::filesystem::exists(particleDict)) {
        try {
            shapes = generation::regionFaces(core::Dictionary::fromFile(particleDict), Dim);
        } catch (const std::exception& e) {
            core::warning(particleDict.string() + " not compared with the particles: " + e.what());
        }
    }
    const auto& set = start.particles;
    for (const auto& r : start.extras.regions) {
        VecD<Dim> lo = VecD<Dim>::Constant(std::numeric_limits<double>::max());
        VecD<Dim> hi = -lo;
        std::size_t count = 0;
        for (std::size_t i = 0; i < set.size(); ++i) {
            if (r.contains(set.id[i])) {
                lo = lo.cwiseMin(set.position[i]);
                hi = hi.cwiseMax(set.position[i]);
                ++count;
            }
        }
        const auto shape = std::find_if(shapes.begin(), shapes.end(),
                                        [&r](const auto& s) { return s.name == r.name; });
        std::string line = "  " + generation::describeVolume(
                                      r.name, count, dx, Dim,
                                      shape != shapes.end() ? shape->shapeVolume : std::nullopt);
        if (count > 0) {
            line += ", box " + point<Dim>(lo) + " to " + point<Dim>(hi) + " m";
        }
        core::info(line);
        if (shape != shapes.end()) {
            for (const auto& f : shape->movedFaces) {
                core::info("    " + generation::describe(f, dx));
            }
        }
    }
}

template <int Dim>
void reportParticles(const std::filesystem::path& file, const io::SphDict& sph, double dx,
                     double support) {
    const auto start = io::readParticleFile<Dim>(file);
    const auto& set = start.particles;
    std::array<std::size_t, 3> count{};
    VecD<Dim> lo = VecD<Dim>::Constant(std::numeric_limits<double>::max());
    VecD<Dim> hi = -lo;
    for (std::size_t i = 0; i < set.size(); ++i) {
        ++count[static_cast<std::size_t>(set.kind[i])];
        lo = lo.cwiseMin(set.position[i]);
        hi = hi.cwiseMax(set.position[i]);
    }
    core::info("Particles " + file.string() + " at time " + core::formatNumber(start.time) + ":");
    core::info("  fluid " + std::to_string(count[0]) + ", wall " + std::to_string(count[1]) +
               ", moving wall " + std::to_string(count[2]));
    core::info("  bounding box min " + point<Dim>(lo) + " max " + point<Dim>(hi) + " m");
    reportRegions(start, file.parent_path().parent_path() / "system" / "particleDict", dx);
    core::info("  particleSpacing " + core::formatNumber(dx) + " m, kernel " + sph.kernel.type +
               ", h " + core::formatNumber(sph.kernel.smoothingLengthRatio * dx) + " m, support " +
               core::formatNumber(support) + " m");
    if (count[1] + count[2] == 0) {
        return;
    }
    const auto cover = wallCover(set, dx, support, solvers::periodicDomain<Dim>(sph));
    if (cover.short_ > 0) {
        core::warning("the wall behind " + std::to_string(cover.short_) + " of the " +
                      std::to_string(cover.nextToWalls) +
                      " fluid particles next to walls is thinner than the kernel support (" +
                      core::formatNumber(support / dx) +
                      " dx): " + core::formatNumber(cover.thinnest / dx) + " dx at " +
                      point<Dim>(cover.where.template head<Dim>()) +
                      "; their kernels reach past the wall (give the walls more layers)");
    } else if (cover.nextToWalls > 0) {
        core::info("  walls: at least " + core::formatNumber(cover.thinnest / dx) +
                   " dx deep behind the fluid next to them (kernel support " +
                   core::formatNumber(support / dx) + " dx)");
    }
}

void reportTimeStep(const solvers::StepSolver& solver, const io::SphDict& sph) {
    const auto criteria = solver.timeStepCriteria();
    const auto& limit = solvers::limitingCriterion(criteria);
    core::info("Time step at the start time (doc/theory.md §8.5):");
    for (const auto& c : criteria) {
        const bool binds = c.value < std::numeric_limits<double>::max();
        core::info("  " + c.name + " " +
                   (binds ? core::formatNumber(c.value) + " s" : std::string("(no limit)")) + "  " +
                   c.words + (&c == &limit ? "  <- limits the step" : ""));
    }
    const double dt = solver.stableTimeStep();
    if (sph.time.fixedDeltaT) {
        core::info("  fixedDeltaT " + core::formatNumber(*sph.time.fixedDeltaT) +
                   " s sets the step");
    }
    const double steps = std::ceil((sph.time.endTime - solver.time()) / dt);
    core::info("  deltaT " + core::formatNumber(dt) + " s: about " + core::formatNumber(steps) +
               " steps to endTime " + core::formatNumber(sph.time.endTime) +
               " s at this step (it changes as the flow does)");
}

template <int Dim>
int check(const std::filesystem::path& caseDir, const io::SphDict& sph) {
    // The solver's own set-up, its banner printed as the solver prints it.
    const auto create = sph.solver == "iisph" ? iisph::createIisphSolver : wcsph::createWcsphSolver;
    const double before = residentBytes();
    solvers::SetupMode mode;
    mode.checkOnly = true;
    const auto solver = create(caseDir, sph, std::cout, mode);
    const double after = residentBytes();
    std::cout.flush();
    const double dx = solver->particleSpacing();
    const double support =
        sph.kernel.smoothingLengthRatio * dx * kernels::supportFactor(sph.kernel.type);
    reportParticles<Dim>(solvers::startFile(caseDir, sph), sph, dx, support);
    reportTimeStep(*solver, sph);
    if (after > 0.0) {
        const double mib = 1024.0 * 1024.0;
        core::info("Memory: " + core::formatNumber(after / mib) +
                   " MiB resident after the set-up, of which the solver's set-up took " +
                   core::formatNumber((after - before) / mib) + " MiB (" +
                   core::formatNumber(std::round((after - before) /
                                                 static_cast<double>(solver->particleCount()))) +
                   " bytes per particle); the run holds about this much");
    }
    core::info("The case reads without errors: " + sph.solver + "Solver will start on it.");
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    return core::runApplication(
        "checkCase",
        "Sets the case up as its solver does, stops before the first step, and reports.", argc,
        argv, [](const core::Arguments& args) {
            const auto sph = io::readSphDict(args.caseDir / "system" / "sphDict");
            core::info("sphDict: solver " + sph.solver + ", " + std::to_string(sph.dimensions) +
                       "D, endTime " + core::formatNumber(sph.time.endTime) + " s, writeInterval " +
                       core::formatNumber(sph.time.writeInterval) + " s");
            return sph.dimensions == 2 ? check<2>(args.caseDir, sph) : check<3>(args.caseDir, sph);
        });
}
