// SPDX-License-Identifier: Apache-2.0
// IISPH (Ihmsen et al. 2014) validation on its tutorials:
// - tutorials/iisph/hydrostaticTank2D: after settling, the pressure averaged over every step of
//   1 s <= t <= 1.5 s matches rho0 g (H - y) within 1 % in the bottom row; the mean compression
//   max(0, rho/rho0 - 1) over the fluid stays at most 0.1 % in every step; no fluid particle
//   ever crosses a wall surface.
// - tutorials/iisph/damBreak2D: the surge front and column height criteria of the WCSPH dam
//   break (DamBreak.hpp: 5 % each); the mean time step is at least 10 times WCSPH's on the same
//   particles with soundSpeed: auto (tutorials/wcsph/damBreak2D, run here too); in every step
//   the pressure solve's error (its linear estimate of the mean compression) is at most its
//   target 0.1 %, the mean compression of the density summed after the move at most 1.01 times
//   that estimate (where it is at least half the target), and the largest compression at most
//   1 %. The summed density differs from the estimate by the estimate's second-order terms in
//   dt: at most 0.43 % of it in this run (2026-12-25). So the compression itself may exceed
//   0.1 % by that much in a step whose solve stopped at the target's edge: it was 0.0998 %
//   until the first solve was solved tighter, then 0.1002 %, which this test's bound of 0.1 %
//   on it had failed by chance.
// - the relaxation (pressureSolve.hpp): on the tank at h/dx = 2, where relaxation 0.5 diverged
//   in the second step, the lattice bound 2 / mu_max of kernels::latticeJacobiSpectralRadius
//   separates the sweeps that diverge (1.15 x the bound: the divergence guard halves it) from
//   those that do not (0.95 x); relaxation auto (0.85 x) runs 0.3 s with compression at most
//   0.1 % and stays at rest.

#include "DamBreak.hpp"
#include "ValidationCase.hpp"
#include "kernels/LatticeStability.hpp"
#include "kernels/WendlandC2.hpp"
#include "models/pressure/SymmetricPressureGradient.hpp"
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
    /// The largest error a pressure solve stopped at (its linear estimate, pressureSolve.hpp).
    double worstSolveError = 0.0;
    /// The largest mean compression of the summed density after a step over the error its
    /// solve estimated, over the steps whose solve stopped at half its target or more.
    double worstCompressionOverEstimate = 0.0;
    double lastSolveError = 0.0;
    void add(const solvers::StepReport& r, const iisph::PressureSolveResult& solve,
             double target = 0.0) {
        ++steps;
        worstMeanCompression = std::max(worstMeanCompression, r.meanDensityError);
        worstMaxCompression = std::max(worstMaxCompression, r.maxDensityError);
        iterations += solve.iterations;
        // The report's density is the one summed at the start of this step: the last step's
        // solve and move gave it.
        if (target > 0.0 && lastSolveError >= 0.5 * target) {
            worstCompressionOverEstimate =
                std::max(worstCompressionOverEstimate, r.meanDensityError / lastSolveError);
        }
        lastSolveError = solve.densityError;
        worstSolveError = std::max(worstSolveError, solve.densityError);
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
        stats.add(solver.report(), solver.lastSolve());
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
    const double maxDensityError = 0.001; // the tutorial's pressureSolver.maxDensityError
    StepStatistics stats;
    const auto start = Clock::now();
    const int rc = validation::run(solver, 0.2, 0.005, log, [&](double t, bool sample) {
        stats.add(solver.report(), solver.lastSolve(), maxDensityError);
        if (sample) {
            history.sample(solver.particles(), t);
        }
    });
    const double iisphSeconds = secondsSince(start);
    ASSERT_EQ(rc, 0) << log.str();
    const auto e = history.errors();
    const double iisphMeanStep = 0.2 / double(stats.steps);
    std::printf("iisph damBreak2D: surge front RMS error %.2f %% unshifted, %.2f %% with T shifted "
                "by %.2f; column height max error %.2f %% (%+.2f %% at tau %.2f); mean step %.3g "
                "s = %.1f x WCSPH's %.3g s; worst mean compression of a step %.3f %%, worst "
                "particle %.2f %% (the solves' worst estimate %.4f %%, the compression at most "
                "%.4f times it); %.1f pressure iterations per step; wall time %.1f s (WCSPH %.1f "
                "s)\n",
                100.0 * e.frontUnshifted, 100.0 * e.front, e.shift, 100.0 * e.column(),
                100.0 * e.columnSigned, e.columnTau, iisphMeanStep, iisphMeanStep / wcsphMeanStep,
                wcsphMeanStep, 100.0 * stats.worstMeanCompression,
                100.0 * stats.worstMaxCompression, 100.0 * stats.worstSolveError,
                stats.worstCompressionOverEstimate, double(stats.iterations) / double(stats.steps),
                iisphSeconds, wcsphSeconds);
    EXPECT_LT(e.front, 0.05);
    EXPECT_LE(e.shift, 0.2);
    EXPECT_LT(e.column(), 0.05);
    EXPECT_GE(iisphMeanStep, 10.0 * wcsphMeanStep);
    // Every solve met its target, and the summed density after the move is what its linear
    // estimate said, within 1 % of it (see the header).
    EXPECT_LE(stats.worstSolveError, maxDensityError);
    EXPECT_LE(stats.worstCompressionOverEstimate, 1.01);
    EXPECT_LE(stats.worstMaxCompression, 0.01);
}

TEST(IisphPressureSolve, TheLatticeBoundSeparatesConvergingFromDivergingSweeps) {
    // The tank at h/dx = 2, where the paper's relaxation 0.5 diverged: the lattice bound
    // 2 / mu_max (kernels::latticeJacobiSpectralRadius) is 0.35 there.
    const double dx = 0.01, ratio = 2.0;
    const kernels::WendlandC2<2> W(ratio * dx);
    const double scale = models::SymmetricPressureGradient::forLattice<2>(W, dx, true).latticeScale;
    const double bound = 2.0 / kernels::latticeJacobiSpectralRadius<2>(W, dx, scale);
    struct Run {
        std::string log;
        double relaxation;
        StepStatistics stats;
        double maxSpeed;
    };
    const auto runTank = [&](const std::string& name, const std::string& relaxation,
                             double endTime) {
        validation::ValidationCase c("iisph/hydrostaticTank2D", name);
        c.set("system/sphDict", "kernel.smoothingLengthRatio", validation::exact(ratio));
        c.set("system/sphDict", "pressureSolver.relaxation", relaxation);
        c.generate<2>();
        std::stringstream log;
        iisph::IisphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>("iisph"), log);
        Run r{"", 0.0, {}, 0.0};
        const int rc = validation::run(solver, endTime, 0.05, log, [&](double, bool) {
            r.stats.add(solver.report(), solver.lastSolve());
        });
        EXPECT_EQ(rc, 0) << log.str();
        r.log = log.str();
        r.relaxation = solver.lastSolve().relaxation;
        r.maxSpeed = solver.report().maxSpeed;
        return r;
    };
    const std::string diverged = "the pressure solve diverged";
    const auto above = runTank("iisph_above", validation::exact(1.15 * bound), 0.05);
    const auto below = runTank("iisph_below", validation::exact(0.95 * bound), 0.05);
    const auto automatic = runTank("iisph_auto", "auto", 0.3);
    std::printf("iisph h/dx = 2: lattice bound 2 / mu_max = %.3f; from 1.15 x it the guard left "
                "%.3g; from 0.95 x it %.3g; auto %.3g (0.3 s: worst mean compression of a step "
                "%.3f %%, %.1f iterations per step, final max speed %.3g m/s)\n",
                bound, above.relaxation, below.relaxation, automatic.relaxation,
                100.0 * automatic.stats.worstMeanCompression,
                double(automatic.stats.iterations) / double(automatic.stats.steps),
                automatic.maxSpeed);
    EXPECT_NEAR(bound, 0.353, 0.01); // the Fourier analysis, doc/theory.md §10.3
    // Above the bound the sweep diverges: the guard halves the relaxation (and warns at set-up).
    EXPECT_NE(above.log.find(diverged), std::string::npos);
    EXPECT_NE(above.log.find("is at or above the largest"), std::string::npos);
    EXPECT_LT(above.relaxation, 1.15 * bound);
    // Below it, and with auto (0.85 of it), nothing diverges, and the tank stays at rest.
    EXPECT_EQ(below.log.find(diverged), std::string::npos) << below.log;
    EXPECT_EQ(automatic.log.find(diverged), std::string::npos) << automatic.log;
    EXPECT_DOUBLE_EQ(automatic.relaxation, 0.85 * bound);
    EXPECT_LE(automatic.stats.worstMeanCompression, 0.001);
    EXPECT_LT(automatic.maxSpeed, 0.1);
}
