// SPDX-License-Identifier: Apache-2.0
// bench/iisphDamBreak3D: the benchmark scene of ../shared/docs/benchmark-scene.md with the IISPH
// solver (BenchScene.hpp).
//
//   build/native/bin/iisphDamBreak3D [n] [steps] [kernel] [verbose] [skin] [maxDensityError]
//                    [chebyshev]
//                    (defaults: 30 20 both quiet, the solver's skin, 0.1 % (in percent), 0: the
//                    plain sweeps)
//
// steps may be a simulated time instead, "0.1s": the solver steps until it has simulated that
// long (bench/compareSplishSplash compares the same stretch of flow with SPlisHSPlasH's IISPH).
//
// Mean density error 0.1 % (pressureSolver.maxDensityError; relaxation auto: at most 0.5, within
// the lattice's bound; 2 to 100 iterations), velocity-CFL time step 0.3 h / max|v| capped at 5 ms,
// Morris viscosity (nu = 1e-6), Adami-extrapolated walls. "like-for-like": cubic spline with h = dx
// (support 2 dx, as the peers' figures); "default": Wendland C2 at h = 1.39 dx (the project's
// default). Threads: OMP_NUM_THREADS. No output while stepping. Prints the particle-steps per
// second, the pressure iterations per step and the cost of one iteration.

#include "kernels/Kernels.hpp"
#include "solvers/iisph/IisphSolver.hpp"

#include "BenchScene.hpp"
#include "BenchUtil.hpp"
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

using namespace sluice;
using Clock = std::chrono::steady_clock;

namespace {

template <class Kernel>
void run(const char* label, int n, int maxSteps, double endTime, const std::string& kernel,
         double hOverDx, bool verbose, double skin, double maxDensityError, double chebyshev) {
    const auto t0 = Clock::now();
    auto data = bench::damBreakScene(n, kernel, hOverDx);
    if (skin >= 0.0) {
        data.sph.neighbourSearch.skin = skin;
    }
    data.sph.solver = "iisph";
    data.sph.pressureSolver.maxDensityError = maxDensityError;
    data.sph.pressureSolver.chebyshev = chebyshev;
    data.sph.time.fixedDeltaT.reset();
    data.sph.time.maxDeltaT = 0.005;
    data.sph.time.courantNumber = 0.3;
    std::stringstream log;
    iisph::IisphSolver<3, Kernel> solver(std::move(data), log);
    const double startup = std::chrono::duration<double>(Clock::now() - t0).count();
    const auto before = solver.stageTimes();
    const long iterationsBefore = solver.pressureIterations();
    double simulated = 0.0;
    const auto t1 = Clock::now();
    int steps = 0;
    double compressionSum = 0.0; // verbose: over the steps after the first (what a solve left)
    for (int s = 0; s < maxSteps && simulated < endTime * (1.0 - 1e-12); ++s, ++steps) {
        const double dt = solver.stableTimeStep();
        solver.advance(dt, solver.time() + dt);
        simulated += dt;
        if (verbose) {
            const auto r = solver.report();
            std::printf("  step %d: dt %.3g s, %d iterations, solver error %.3g %%, max speed %.3g "
                        "m/s, compression mean %.3f %% max %.2f %%\n",
                        s + 1, dt, solver.lastSolve().iterations,
                        100.0 * solver.lastSolve().densityError, r.maxSpeed,
                        100.0 * r.meanDensityError, 100.0 * r.maxDensityError);
            compressionSum += s > 0 ? r.meanDensityError : 0.0;
        }
    }
    if (verbose && steps > 1) {
        // The density of each step's start, as bench/splishsplashCompression takes SPlisHSPlasH's.
        std::printf("  compression mean over steps 2 to %d: %.4f %%\n", steps,
                    100.0 * compressionSum / (steps - 1));
    }
    const double wall = std::chrono::duration<double>(Clock::now() - t1).count();
    const auto after = solver.stageTimes();
    const double iterations = double(solver.pressureIterations() - iterationsBefore);
    const double fluid = static_cast<double>(solver.fluidParticleCount());
    const double pressureMs = after.pressure - before.pressure;
    std::printf(
        "%s: %s h/dx = %.1f, n = %d: %.0f fluid + %zu wall particles, %d threads, %d steps\n",
        label, kernel.c_str(), hOverDx, n, fluid,
        solver.particleCount() - solver.fluidParticleCount(), omp_get_max_threads(), steps);
    std::printf("  fluid particle-steps/s %.3g   ms/step %.1f   mean dt %.3g s   start-up %.2f s\n",
                fluid * steps / wall, 1e3 * wall / steps, simulated / steps, startup);
    std::printf(
        "  simulated %.6g s in %.4g s of stepping: %.3g fluid particle-seconds per second\n",
        simulated, wall, fluid * simulated / wall);
    std::printf("  pressure iterations per step %.1f, ms per iteration %.1f\n", iterations / steps,
                pressureMs / iterations);
    std::printf("  neighbour listings %ld in %d steps\n", solver.neighbourListings(), steps);
    if (const auto w = log.str().find("Warning"); w != std::string::npos) {
        std::printf("  %s", log.str().substr(w, log.str().find('\n', w) - w + 1).c_str());
    }
    std::printf("  pairs per step %.3g (%.1f per particle)\n", solver.pairCount(),
                solver.pairCount() / static_cast<double>(solver.particleCount()));
    std::printf("  ms/step: neighbours %.1f  density %.1f  advection %.1f  pressure solve %.1f  "
                "integration %.1f\n",
                (after.neighbours - before.neighbours) / steps,
                (after.density - before.density) / steps,
                (after.advection - before.advection) / steps, pressureMs / steps,
                (after.integration - before.integration) / steps);
    const auto r = solver.report();
    std::printf("  peak RSS %.0f MiB (%.0f bytes per particle); after %d steps max speed %.3g m/s, "
                "compression mean %.3f %% max %.2f %%\n",
                bench::peakMemoryMiB(),
                bench::peakMemoryMiB() * 1048576.0 / static_cast<double>(solver.particleCount()),
                steps, r.maxSpeed, 100.0 * r.meanDensityError, 100.0 * r.maxDensityError);
}

} // namespace

int main(int argc, char** argv) {
    const int n = argc > 1 ? std::atoi(argv[1]) : 30;
    const std::string stepsArg = argc > 2 ? argv[2] : "20";
    const bool byTime = !stepsArg.empty() && stepsArg.back() == 's';
    const int steps = byTime ? 1000000 : std::atoi(stepsArg.c_str());
    const double endTime = byTime ? std::atof(stepsArg.c_str()) : 1e300;
    const std::string which = argc > 3 ? argv[3] : "both";
    const bool verbose = argc > 4 && std::string(argv[4]) == "verbose";
    const double skin = argc > 5 ? std::atof(argv[5]) : -1.0; // < 0: the solver's default
    const double maxDensityError = argc > 6 ? 0.01 * std::atof(argv[6]) : 0.001;
    const double chebyshev = argc > 7 ? std::atof(argv[7]) : 0.0; // pressureSolver.chebyshev
    if (!bench::knownSetting("iisphDamBreak3D", which)) {
        return 1;
    }
    if (which == "both" || which == "likeForLike") {
        run<kernels::CubicSpline<3>>("like-for-like", n, steps, endTime, "cubicSpline", 1.0,
                                     verbose, skin, maxDensityError, chebyshev);
    }
    if (which == "both" || which == "default") {
        run<kernels::WendlandC2<3>>("default", n, steps, endTime, "wendlandC2", 1.39, verbose, skin,
                                    maxDensityError, chebyshev);
    }
    return 0;
}
