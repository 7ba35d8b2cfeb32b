// SPDX-License-Identifier: Apache-2.0
// bench/wcsphDamBreak3D: the benchmark scene of doc/benchmark-scene.md with the WCSPH solver.
//
//   build/native/bin/wcsphDamBreak3D [n] [steps] [kernel] [skin]   (defaults: 30 40 both, the
//   solver's skin)
//
// skin: neighbourSearch.skin, the Verlet skin over the support radius (0: list every step).
//
// Tank x in [-2, 2], y in [0, 3], z in [-0.5, 0.5] m, open at the top, 3 layers of wall
// particles; water x in [-2, -1], y in [0, 2] at rest against the x = -2 wall; cubic lattice
// dx = 1/n with fluid centres dx, 2 dx, ..., L - dx from the walls: (n-1)(2n-1)(n-1) fluid
// particles (n = 30: 49 619; n = 47: 196 788). Tait gamma = 7, c0 = 10 sqrt(2 g H) = 62.6 m/s,
// fixed dt = 0.4 dx / c0, Morris viscosity (nu = 1e-6), Fourtakas diffusion, Adami walls,
// leapfrog. "like-for-like": cubic spline with h = dx (support 2 dx, as the peers' figures);
// "default": Wendland C2 at h = 1.39 dx (the project's default). Threads: OMP_NUM_THREADS. No
// output while stepping.

#include "kernels/Kernels.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include "BenchScene.hpp"
#include "BenchUtil.hpp"
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

using namespace sluice;
using Clock = std::chrono::steady_clock;

namespace {

template <class Kernel>
void run(const char* label, int n, int steps, const std::string& kernel, double hOverDx,
         double skin) {
    const auto t0 = Clock::now();
    auto data = bench::damBreakScene(n, kernel, hOverDx);
    if (skin >= 0.0) {
        data.sph.neighbourSearch.skin = skin;
    }
    const double skinUsed =
        data.sph.neighbourSearch.skin.value_or(wcsph::WcsphSolver<3, Kernel>::defaultSkin);
    std::stringstream log;
    wcsph::WcsphSolver<3, Kernel> solver(std::move(data), log);
    const double startup = std::chrono::duration<double>(Clock::now() - t0).count();
    const double dt = solver.stableTimeStep();
    const auto before = solver.stageTimes();
    const auto t1 = Clock::now();
    for (int s = 0; s < steps; ++s) {
        solver.advance(dt, solver.time() + dt);
    }
    const double wall = std::chrono::duration<double>(Clock::now() - t1).count();
    const auto after = solver.stageTimes();
    const double fluid = static_cast<double>(solver.fluidParticleCount());
    const double perStep = 1e3 * wall / steps;
    std::printf(
        "%s: %s h/dx = %.1f, n = %d: %.0f fluid + %zu wall particles, %d threads, %d steps\n",
        label, kernel.c_str(), hOverDx, n, fluid,
        solver.particleCount() - solver.fluidParticleCount(), omp_get_max_threads(), steps);
    std::printf("  fluid particle-steps/s %.3g   ms/step %.1f   start-up %.2f s\n",
                fluid * steps / wall, perStep, startup);
    std::printf("  neighbour listings %ld in %d steps (skin %.3g of the support radius)\n",
                solver.neighbourListings(), steps, skinUsed);
    std::printf("  pairs per step %.3g (%.1f per particle), pair interactions/s %.3g\n",
                solver.pairCount(),
                solver.pairCount() / static_cast<double>(solver.particleCount()),
                2.0 * solver.pairCount() * steps / wall);
    std::printf("  ms/step: neighbours %.1f  density %.1f  walls+pressure %.1f  forces %.1f  "
                "integration %.1f\n",
                (after.neighbours - before.neighbours) / steps,
                (after.density - before.density) / steps, (after.walls - before.walls) / steps,
                (after.forces - before.forces) / steps,
                (after.integration - before.integration) / steps);
    std::printf(
        "  peak RSS %.0f MiB (%.0f bytes per particle), max speed after %d steps %.3g m/s\n",
        bench::peakMemoryMiB(),
        bench::peakMemoryMiB() * 1048576.0 / static_cast<double>(solver.particleCount()), steps,
        solver.report().maxSpeed);
}

} // namespace

int main(int argc, char** argv) {
    const int n = argc > 1 ? std::atoi(argv[1]) : 30;
    const int steps = argc > 2 ? std::atoi(argv[2]) : 40;
    const std::string which = argc > 3 ? argv[3] : "both";
    const double skin = argc > 4 ? std::atof(argv[4]) : -1.0; // < 0: the case default
    if (!bench::knownSetting("wcsphDamBreak3D", which)) {
        return 1;
    }
    if (which == "both" || which == "likeForLike") {
        run<kernels::CubicSpline<3>>("like-for-like", n, steps, "cubicSpline", 1.0, skin);
    }
    if (which == "both" || which == "default") {
        run<kernels::WendlandC2<3>>("default", n, steps, "wendlandC2", 1.39, skin);
    }
    return 0;
}
