// SPDX-License-Identifier: Apache-2.0
// The function objects (postprocessing/) against a case with a known answer: water at rest in
// the hydrostatic tank (H = 0.4 m, dx = 1 cm), WCSPH and IISPH, run to t = 1 s with every
// object writing each 0.01 s, the rows of 0.5 s <= t <= 1 s averaged (the start-up sloshing
// has settled by then):
// - probes at depth 0.3 m and 0.1 m read rho0 g depth within 1 %; a probe 5 cm above the
//   surface (beyond the kernel support) reads nan;
// - a wallPressure sensor on the floor reads rho0 g H within 1 %;
// - freeSurfaceGauge lines read the water height H within dx;
// - forces on the tank region (floor and sides) has the fluid's weight M g as its vertical part
//   within 1 %, M from summary, and a horizontal part below 1e-6 of it;
// - summary's mass is constant to round-off (1e-12), its particle count constant;
// - surgeFront along +x is the tank's inner width 0.4 m within dx.

#include "ValidationCase.hpp"
#include "kernels/WendlandC2.hpp"
#include "solvers/iisph/IisphSolver.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

using namespace sluice;

using validation::readRows;

namespace {

constexpr double rho0 = 1000.0, g = 9.81, H = 0.4, dx = 0.01;

/// Mean of column `c` over the rows with 0.5 <= t <= 1.
double settledMean(const std::vector<std::vector<double>>& rows, std::size_t c) {
    double sum = 0;
    int n = 0;
    for (const auto& r : rows) {
        if (r[0] >= 0.5 - 1e-9) {
            sum += r[c];
            ++n;
        }
    }
    EXPECT_GT(n, 40);
    return sum / n;
}

template <class Solver>
void checkTank(const std::string& solverName) {
    validation::ValidationCase c(solverName + "/hydrostaticTank2D",
                                 "functionObjects_" + solverName);
    c.set("system/sphDict", "time.endTime", "1.0");
    c.set("system/sphDict", "functions",
          "{probes: {type: probes, points: [[0.2, 0.1], [0.2, 0.3], [0.2, 0.45]], writeInterval: "
          "0.01}, floorSensor: {type: wallPressure, points: [[0.2, 0]], normal: [0, 1], radius: "
          "0.01, writeInterval: 0.01}, gauges: {type: freeSurfaceGauge, points: [[0.1, 0], [0.25, "
          "0]], writeInterval: 0.01}, tank: {type: forces, region: tank, writeInterval: 0.01}, "
          "run: {type: summary, writeInterval: 0.01}, front: {type: surgeFront, writeInterval: "
          "0.01}}");
    c.generate<2>();
    std::stringstream log;
    {
        Solver solver(c.load<2>(solverName), log);
        EXPECT_EQ(validation::run(solver, 1.0, 0.5, log, [](double, bool) {}), 0) << log.str();
    }
    const auto pressure = readRows(c.dir(), "probes", "pressure");
    const double deep = settledMean(pressure, 1), shallow = settledMean(pressure, 2);
    int above = 0;
    for (const auto& r : pressure) {
        above += std::isnan(r[3]) ? 1 : 0;
    }
    const double floor = settledMean(readRows(c.dir(), "floorSensor", "pressure"), 1);
    const auto elevation = readRows(c.dir(), "gauges", "elevation");
    const auto force = readRows(c.dir(), "tank", "force");
    const auto summary = readRows(c.dir(), "run", "summary");
    double massMin = 1e300, massMax = 0, countMin = 1e300, countMax = 0;
    for (const auto& r : summary) {
        massMin = std::min(massMin, r[2]);
        massMax = std::max(massMax, r[2]);
        countMin = std::min(countMin, r[5]);
        countMax = std::max(countMax, r[5]);
    }
    const double weight = massMax * g;
    const double forceY = settledMean(force, 2), forceX = settledMean(force, 1);
    const double front = settledMean(readRows(c.dir(), "front", "front"), 1);
    std::printf(
        "%s tank, mean over 0.5-1 s: probes %.2f %% (depth 0.3 m), %.2f %% (0.1 m), %d of %zu rows "
        "nan above the surface; floor sensor %.2f %%; gauges %.4f m, %.4f m (H = 0.4); forces "
        "vertical %.2f %% of the weight %.2f N/m, horizontal %.1e N/m; mass varies by %.1e; front "
        "%.4f m\n",
        solverName.c_str(), 100 * (deep / (rho0 * g * 0.3) - 1),
        100 * (shallow / (rho0 * g * 0.1) - 1), above, pressure.size(),
        100 * (floor / (rho0 * g * H) - 1), settledMean(elevation, 1), settledMean(elevation, 2),
        100 * (-forceY / weight - 1), weight, forceX, (massMax - massMin) / massMax, front);
    EXPECT_NEAR(deep / (rho0 * g * 0.3), 1.0, 0.01);
    EXPECT_NEAR(shallow / (rho0 * g * 0.1), 1.0, 0.01);
    EXPECT_EQ(above, static_cast<int>(pressure.size()));
    EXPECT_NEAR(floor / (rho0 * g * H), 1.0, 0.01);
    EXPECT_NEAR(settledMean(elevation, 1), H, dx);
    EXPECT_NEAR(settledMean(elevation, 2), H, dx);
    EXPECT_NEAR(-forceY / weight, 1.0, 0.01);
    EXPECT_LT(std::abs(forceX), 1e-6 * weight);
    EXPECT_LE(massMax - massMin, 1e-12 * massMax);
    EXPECT_EQ(countMin, countMax);
    EXPECT_NEAR(front, 0.4, dx);
}

} // namespace

TEST(FunctionObjects, WcsphHydrostaticTankGivesTheKnownAnswers) {
    checkTank<wcsph::WcsphSolver<2, kernels::WendlandC2<2>>>("wcsph");
}

TEST(FunctionObjects, IisphHydrostaticTankGivesTheKnownAnswers) {
    checkTank<iisph::IisphSolver<2, kernels::WendlandC2<2>>>("iisph");
}

// forces reports the force the solver applied (Physics::pairAcceleration, the solver's own pair
// term), whatever the wall treatment, background pressure, tensile correction and viscosity
// model: in the WCSPH dam break (a / dx 20, to t = 2 ms), at every step the fluid's momentum
// balance sum_a m_a a_a = M g - F_walls holds with forces' F_walls to round-off (fluid pairs
// cancel in the sum). Before this, forces used the gauge pressure, Adami's mirror with dynamic
// walls, no tensile term and the uncorrected viscosity.
TEST(FunctionObjects, ForcesAreTheWallTermsTheWcsphSolverApplied) {
    const std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>>
        options = {
            {"defaults", {}},
            {"dynamicWallsBackgroundPressureCleary",
             {{"boundary", "{type: dynamic}"},
              {"equationOfState", "{backgroundPressure: 500}"},
              {"viscosity", "{model: cleary}"}}},
            {"tensileArtificial",
             {{"tensileCorrection",
               "{stabilityNegativeFactor: 0.2, stabilityPositiveFactor: 0.01}"},
              {"viscosity", "{model: artificial, alpha: 0.05}"}}},
            {"latticeCorrectionBackgroundPressure",
             {{"viscosity", "{model: morris, latticeCorrection: true}"},
              {"equationOfState", "{backgroundPressure: 1000}"}}},
        };
    for (const auto& [name, settings] : options) {
        validation::ValidationCase c("wcsph/damBreak2D", "forcesBalance_" + name);
        c.set("system/particleDict", "particleSpacing", "0.0028575");
        c.set("system/sphDict", "functions", "{tank: {type: forces, region: tank}}");
        for (const auto& [key, value] : settings) {
            c.set("system/sphDict", key, value);
        }
        c.generate<2>();
        std::stringstream log;
        std::vector<std::pair<double, Eigen::Vector2d>> momentumRate; // (t, sum_a m_a a_a)
        double weight = 0.0;
        {
            wcsph::WcsphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>(), log);
            const auto observe = [&](double t, bool) {
                const auto& set = solver.particles();
                Eigen::Vector2d sum = Eigen::Vector2d::Zero();
                double mass = 0.0;
                for (std::size_t i = 0; i < set.size(); ++i) {
                    if (set.kindOf(i) == particles::Kind::fluid) {
                        sum += set.mass[i] * solver.acceleration()[i];
                        mass += set.mass[i];
                    }
                }
                weight = mass * g;
                momentumRate.emplace_back(t, sum);
            };
            ASSERT_EQ(validation::run(solver, 0.002, 0.001, log, observe), 0) << log.str();
        }
        const auto rows = readRows(c.dir(), "tank", "force");
        double worst = 0.0, largestWallForce = 0.0;
        std::size_t matched = 0;
        for (const auto& [t, rate] : momentumRate) {
            for (const auto& r : rows) {
                if (std::abs(r[0] - t) <= 1e-10 * t) {
                    const Eigen::Vector2d wallForce(r[1], r[2]);
                    const Eigen::Vector2d onFluid = Eigen::Vector2d(0.0, -weight) - wallForce;
                    worst = std::max(worst, (onFluid - rate).norm());
                    largestWallForce = std::max(largestWallForce, wallForce.norm());
                    ++matched;
                }
            }
        }
        std::printf("%s: %zu steps, fluid weight %.4g N/m, wall force up to %.4g N/m, momentum "
                    "balance off by %.2e N/m at most\n",
                    name.c_str(), matched, weight, largestWallForce, worst);
        EXPECT_GT(matched, 20u);
        EXPECT_GT(largestWallForce, 0.5 * weight);
        EXPECT_LT(worst, 1e-9 * weight);
    }
}
