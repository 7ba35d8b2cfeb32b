// SPDX-License-Identifier: Apache-2.0
// tutorials/wcsph/couette2D as a test: start-up plane Couette flow between a fixed plate and a
// plate moving at U = 2.5e-5 m/s (kind movingWall, Adami no-slip at its velocity), nu = 1e-6
// m^2/s, L = 1 mm, L/dx = 20, for WCSPH (h/dx 2) and IISPH (h/dx 1.5), against the series
// solution (refdata/analytic.py, couette_transient): within 2 % of U at t = 0.1 s and at
// t = 1 s (steady to 5e-5); the moving plate stays a plate (its particles move at U, keep their
// height); and the forces function object on it gives the steady shear mu U / L times its length
// within 2 %, against the direction of motion.

#include "ValidationCase.hpp"
#include "kernels/WendlandC2.hpp"
#include "solvers/iisph/IisphSolver.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

using namespace sluice;
using validation::exact;

namespace {

constexpr double U = 2.5e-5, nu = 1.0e-6, L = 1.0e-3, length = 8.0e-4; // periodic length

double couette(double y, double t) {
    double u = U * y / L;
    for (int n = 1; n <= 200; ++n) {
        u += 2.0 * U / (n * std::numbers::pi) * (n % 2 ? -1.0 : 1.0) *
             std::sin(n * std::numbers::pi * y / L) *
             std::exp(-nu * n * n * std::numbers::pi * std::numbers::pi * t / (L * L));
    }
    return u;
}

template <class Solver>
void checkCouette(const std::string& solverName, double hOverDx) {
    validation::ValidationCase c("wcsph/couette2D", "couette_" + solverName);
    const double dx = L / 20;
    c.set("system/sphDict", "solver", solverName);
    c.set("system/sphDict", "kernel.smoothingLengthRatio", exact(hOverDx));
    c.set("system/particleDict", "particleSpacing", exact(dx));
    // 16 dx along the channel, at least 3 kernel supports.
    c.set("system/particleDict", "regions",
          "[{name: water, kind: fluid, box: {min: [0, 0], max: [8.0e-4, 1.0e-3]}}, {name: "
          "fixedPlate, kind: wall, box: {min: [0, -2.0e-4], max: [8.0e-4, 0]}}, {name: "
          "movingPlate, kind: movingWall, box: {min: [0, 1.0e-3], max: [8.0e-4, 1.2e-3]}, "
          "velocity: [2.5e-5, 0]}]");
    c.set("system/sphDict", "domain", "{min: [0, -2.0e-4], max: [8.0e-4, 1.2e-3], periodic: [x]}");
    c.set("system/sphDict", "functions",
          "{plate: {type: forces, region: movingPlate, writeInterval: 0.05}}");
    c.generate<2>();
    std::stringstream log;
    Solver solver(c.load<2>(solverName), log);
    double early = 0, steady = 0, plateSpeedError = 0, plateDrift = 0;
    const int rc = validation::run(solver, 1.0, 0.1, log, [&](double t, bool sample) {
        const auto& set = solver.particles();
        for (std::size_t i = 0; i < set.size(); ++i) {
            if (set.kindOf(i) == particles::Kind::movingWall) {
                plateSpeedError =
                    std::max(plateSpeedError, (set.velocity[i] - Eigen::Vector2d(U, 0)).norm() / U);
                plateDrift =
                    std::max(plateDrift, std::abs(std::fmod(set.position[i].y(), dx) - 0.5 * dx));
            }
        }
        const bool atEarly = std::abs(t - 0.1) < 1e-9, atEnd = std::abs(t - 1.0) < 1e-9;
        if (!sample || !(atEarly || atEnd)) {
            return;
        }
        double worst = 0;
        for (std::size_t i = 0; i < set.size(); ++i) {
            if (set.kindOf(i) == particles::Kind::fluid) {
                worst = std::max(
                    worst, std::abs(set.velocity[i].x() - couette(set.position[i].y(), t)) / U);
            }
        }
        (atEarly ? early : steady) = worst;
    });
    EXPECT_EQ(rc, 0) << log.str();
    // The last row of the plate's force.
    std::ifstream in(c.dir() / "postProcessing" / "plate" / "0" / "force.dat");
    std::string line, last;
    while (std::getline(in, line)) {
        if (!line.empty() && line[0] != '#') {
            last = line;
        }
    }
    std::istringstream words(last);
    double t = 0, fx = 0;
    words >> t >> fx;
    const double shear = -1000.0 * nu * U / L * length;
    std::printf("couette2D %s, L/dx = 20, h/dx = %.1f: max error / U %.2f %% (t = 0.1 s), %.2f %% "
                "(1 s); plate force %.4g N/m at t = %g s against mu U / L x length = %.4g (%+.2f "
                "%%); plate speed error %.1e, height drift %.1e m\n",
                solverName.c_str(), hOverDx, 100 * early, 100 * steady, fx, t, shear,
                100 * (fx / shear - 1), plateSpeedError, plateDrift);
    EXPECT_LT(early, 0.02);
    EXPECT_LT(steady, 0.02);
    EXPECT_NEAR(fx / shear, 1.0, 0.02);
    EXPECT_LT(plateSpeedError, 1e-12);
    EXPECT_LT(plateDrift, 1e-12);
}

} // namespace

TEST(Couette, WcsphMovingPlateGivesTheAnalyticProfileAndShear) {
    checkCouette<wcsph::WcsphSolver<2, kernels::WendlandC2<2>>>("wcsph", 2.0);
}

TEST(Couette, IisphMovingPlateGivesTheAnalyticProfileAndShear) {
    checkCouette<iisph::IisphSolver<2, kernels::WendlandC2<2>>>("iisph", 1.5);
}
