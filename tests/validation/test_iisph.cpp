// SPDX-License-Identifier: Apache-2.0
// IISPH (Ihmsen et al. 2014) validation on its tutorials:
// - tutorials/iisph/hydrostaticTank2D: after settling, the pressure averaged over every step of
//   1 s <= t <= 1.5 s matches rho0 g (H - y) within 1 % in the bottom row; the mean compression
//   max(0, rho/rho0 - 1) over the fluid stays at most 0.1 % in every step; no fluid particle
//   ever crosses a wall surface.
// - tutorials/iisph/damBreak2D: the surge front and column height criteria of the WCSPH dam
//   break (DamBreak.hpp: 5 % each); the mean time step is at least 10 times WCSPH's on the same
//   particles with soundSpeed: auto (tutorials/wcsph/damBreak2D, run here too); in every step
//   the mean compression is at most 0.1 % and the largest at most 1 %.
// - the divergence guard of pressureSolve.hpp: the tank at h/dx = 2, where relaxation 0.5
//   diverged in the second step, runs 0.3 s with the relaxation halved, compression at most 0.1 %.

#include "DamBreak.hpp"
#include "ValidationCase.hpp"
#include "kernels/WendlandC2.hpp"
#include "solvers/iisph/IisphSolver.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

using namespace sluice;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

struct StepStatistics {
    long steps = 0;
    double worstMeanCompression = 0.0;
    double worstMaxCompression = 0.0;
    long iterations = 0;
    void add(const solvers::StepReport& r, int pressureIterations) {
        ++steps;
        worstMeanCompression = std::max(worstMeanCompression, r.meanDensityError);
        worstMaxCompression = std::max(worstMaxCompression, r.maxDensityError);
        iterations += pressureIterations;
    }
};

} // namespace

TEST(IisphHydrostaticTank, PressureWithinOnePercentCompressionBelowPointOnePercentNoPenetration) {
    validation::ValidationCase c("iisph/hydrostaticTank2D", "iisph_hydrostatic");
    c.generate<2>();
    std::stringstream log;
    iisph::IisphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>("iisph"), log);

    const double rho0 = 1000.0, g = 9.81, W = 0.4, H = 0.4, dx = 0.01;
    double sum = 0.0, count = 0.0, maxPenetration = -1.0;
    StepStatistics stats;
    const int rc = validation::run(solver, 1.5, 0.05, log, [&](double t, bool) {
        stats.add(solver.report(), solver.lastSolve().iterations);
        const auto& set = solver.particles();
        for (std::size_t i = 0; i < set.size(); ++i) {
            if (set.kindOf(i) != particles::Kind::fluid) {
                continue;
            }
            const auto& x = set.position[i];
            maxPenetration = std::max({maxPenetration, -x[0], x[0] - W, -x[1]});
            if (t >= 1.0 - 1e-9 && std::abs(x[0] - 0.5 * W) < 0.1 && x[1] < dx) {
                sum += set.pressure[i];
                count += 1.0;
            }
        }
    });
    ASSERT_EQ(rc, 0) << log.str();
    const double exact = rho0 * g * (H - 0.5 * dx);
    const double bottomError = (sum / count - exact) / exact;
    std::printf("iisph hydrostaticTank2D: bottom-row pressure error %+.2f %% (%.0f samples), worst "
                "mean compression of a step %.3f %%, worst particle %.2f %%, deepest excursion "
                "beyond a wall %.2g m, %.1f pressure iterations per step, final max speed %.3g "
                "m/s\n",
                100.0 * bottomError, count, 100.0 * stats.worstMeanCompression,
                100.0 * stats.worstMaxCompression, maxPenetration,
                double(stats.iterations) / double(stats.steps), solver.report().maxSpeed);
    EXPECT_LT(std::abs(bottomError), 0.01);
    EXPECT_LE(stats.worstMeanCompression, 0.001);
    EXPECT_LT(maxPenetration, 0.0);
}

TEST(IisphDamBreak, FollowsMartinMoyceWithTenTimesTheWcsphStep) {
    // WCSPH on the same particles, for its time step.
    double wcsphMeanStep = 0.0, wcsphSeconds = 0.0;
    {
        validation::ValidationCase c("wcsph/damBreak2D", "iisph_dambreak_wcsph");
        c.generate<2>();
        std::stringstream log;
        wcsph::WcsphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>(), log);
        long steps = 0;
        const auto start = Clock::now();
        ASSERT_EQ(validation::run(solver, 0.2, 0.005, log, [&](double, bool) { ++steps; }), 0)
            << log.str();
        wcsphSeconds = secondsSince(start);
        wcsphMeanStep = 0.2 / double(steps);
    }
    validation::ValidationCase c("iisph/damBreak2D", "iisph_dambreak");
    c.generate<2>();
    std::stringstream log;
    iisph::IisphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>("iisph"), log);
    validation::DamBreakHistory history(solver.kernel().supportRadius());
    StepStatistics stats;
    const auto start = Clock::now();
    const int rc = validation::run(solver, 0.2, 0.005, log, [&](double t, bool sample) {
        stats.add(solver.report(), solver.lastSolve().iterations);
        if (sample) {
            history.sample(solver.particles(), t);
        }
    });
    const double iisphSeconds = secondsSince(start);
    ASSERT_EQ(rc, 0) << log.str();
    const auto e = history.errors();
    const double iisphMeanStep = 0.2 / double(stats.steps);
    std::printf("iisph damBreak2D: surge front RMS error %.2f %% unshifted, %.2f %% with T shifted "
                "by %.2f; column height max error %.2f %%; mean step %.3g s = %.1f x WCSPH's %.3g "
                "s; worst mean compression of a step %.3f %%, worst particle %.2f %%; %.1f "
                "pressure iterations per step; wall time %.1f s (WCSPH %.1f s)\n",
                100.0 * e.frontUnshifted, 100.0 * e.front, e.shift, 100.0 * e.column, iisphMeanStep,
                iisphMeanStep / wcsphMeanStep, wcsphMeanStep, 100.0 * stats.worstMeanCompression,
                100.0 * stats.worstMaxCompression, double(stats.iterations) / double(stats.steps),
                iisphSeconds, wcsphSeconds);
    EXPECT_LT(e.front, 0.05);
    EXPECT_LE(e.shift, 0.2);
    EXPECT_LT(e.column, 0.05);
    EXPECT_GE(iisphMeanStep, 10.0 * wcsphMeanStep);
    EXPECT_LE(stats.worstMeanCompression, 0.001);
    EXPECT_LE(stats.worstMaxCompression, 0.01);
}

TEST(IisphPressureSolve, DivergenceGuardHalvesTheRelaxationAndTheTankStaysAtRest) {
    validation::ValidationCase c("iisph/hydrostaticTank2D", "iisph_guard");
    c.set("system/sphDict", "kernel.smoothingLengthRatio", "2.0");
    c.generate<2>();
    std::stringstream log;
    iisph::IisphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>("iisph"), log);
    StepStatistics stats;
    const int rc = validation::run(solver, 0.3, 0.05, log, [&](double, bool) {
        stats.add(solver.report(), solver.lastSolve().iterations);
    });
    ASSERT_EQ(rc, 0) << log.str();
    std::printf("iisph guard, h/dx = 2: relaxation ended at %.3g, worst mean compression of a step "
                "%.3f %%, worst particle %.2f %%, %.1f iterations per step, final max speed %.3g "
                "m/s\n",
                solver.lastSolve().relaxation, 100.0 * stats.worstMeanCompression,
                100.0 * stats.worstMaxCompression, double(stats.iterations) / double(stats.steps),
                solver.report().maxSpeed);
    EXPECT_NE(log.str().find("the pressure solve diverged with relaxation 0.5"), std::string::npos);
    EXPECT_LT(solver.lastSolve().relaxation, 0.5);
    EXPECT_LE(stats.worstMeanCompression, 0.001);
    EXPECT_LT(solver.report().maxSpeed, 0.1);
}
