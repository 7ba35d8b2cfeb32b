// SPDX-License-Identifier: Apache-2.0
// bench/wcsphIntegrators: the cost of a step of each time integrator of wcsphSolver on the
// benchmark scene (BenchScene.hpp, the same as wcsphDamBreak3D), Wendland C2 at h/dx = 1.3,
// the same fixed dt = 0.4 dx / c0 for all:
//
//   build/native/bin/wcsphIntegrators [n] [steps]     (defaults: 30 20)
//
// leapfrog (one force evaluation and one neighbour search a step) against integrator arkode
// with fixed steps of ARKODE_HEUN_EULER_2_1_2 (2 stages), ARKODE_BOGACKI_SHAMPINE_4_2_3 (4)
// and ARKODE_ZONNEVELD_5_3_4 (5), each stage a force evaluation and a neighbour search. Prints
// ms per step, fluid particle-steps/s, the ratio to leapfrog, and the process's peak memory
// after each run (it only grows: the largest run sets it). Threads: OMP_NUM_THREADS.

#include "kernels/Kernels.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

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

/// ms per step of `steps` steps.
double run(int n, int steps, const std::string& method) {
    auto data = bench::damBreakScene(n, "wendlandC2", 1.3);
    if (!method.empty()) {
        data.sph.integrator.type = "arkode";
        data.sph.integrator.arkodeMethod = method;
    }
    std::stringstream log;
    wcsph::WcsphSolver<3, kernels::WendlandC2<3>> solver(std::move(data), log);
    const double dt = solver.stableTimeStep();
    const auto t0 = Clock::now();
    for (int s = 0; s < steps; ++s) {
        solver.advance(dt, solver.time() + dt);
    }
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    const double fluid = static_cast<double>(solver.fluidParticleCount());
    const auto& t = solver.stageTimes();
    std::printf("%-32s %8.1f ms/step  %9.3g fluid particle-steps/s  (neighbours %.0f, forces "
                "%.0f, density %.0f ms/step)  peak RSS %.0f MiB  max speed %.3g m/s\n",
                method.empty() ? "leapfrog" : method.c_str(), 1e3 * wall / steps,
                fluid * steps / wall, t.neighbours / steps, t.forces / steps, t.density / steps,
                bench::peakMemoryMiB(), solver.report().maxSpeed);
    return 1e3 * wall / steps;
}

} // namespace

int main(int argc, char** argv) {
    const int n = argc > 1 ? std::atoi(argv[1]) : 30;
    const int steps = argc > 2 ? std::atoi(argv[2]) : 20;
    std::printf("wcsphIntegrators: n = %d, %d steps each, %d threads\n", n, steps,
                omp_get_max_threads());
    const double leapfrog = run(n, steps, "");
    for (const char* method :
         {"ARKODE_HEUN_EULER_2_1_2", "ARKODE_BOGACKI_SHAMPINE_4_2_3", "ARKODE_ZONNEVELD_5_3_4"}) {
        const double ms = run(n, steps, method);
        std::printf("%-32s %.2f times leapfrog's cost a step\n", "", ms / leapfrog);
    }
    return 0;
}
