// SPDX-License-Identifier: Apache-2.0
// tutorials/wcsph/damBreak3DObstacle as a test, coarse (dx = 0.055 m, 22 536 particles with the
// walls, to t = 0.5 s): the dam break against a box of SPHERIC Test 2 (Kleefsman et al. 2005). The
// experiment's traces are not in refdata/, so the test holds the run to what shallow-water
// theory (Ritter 1892; refdata/analytic.py, ritter_front) says of its first half second:
//   - the surge front (surgeFront function object) stays behind Ritter's front, x0 - 2 c t
//     with c = sqrt(g H), H = 0.55 m (the real front lags it: 0.50 of Ritter's distance at
//     t = 0.3 s, 0.64 at most, recorded);
//   - the water height at gauge H4 (x = 2.638 m, 0.646 m behind the column's face) follows
//     Ritter's rarefaction, h = (2c + 0.646 / t)^2 / (9 g), within 12 % over t = 0.3 to 0.45 s
//     (the wave reaches it at 0.278 s and is reflected by the back wall at 0.53 s; shallow-water
//     theory drains the column faster than the real, non-hydrostatic flow does);
//   - the water reaches the box's front face (P1 sees pressure) before t = 0.5 s;
//   - no particle is lost.
// The figures go to <build>/validation/damBreak3D.

#include "ValidationCase.hpp"
#include "ValidationResults.hpp"
#include "kernels/WendlandC2.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

using namespace sluice;
using validation::exact;

TEST(DamBreak3D, FollowsShallowWaterTheoryUntilItMeetsTheBox) {
    constexpr double g = 9.81, H = 0.55, x0 = 1.992, endTime = 0.5, gaugeX = 2.638;
    const double c = std::sqrt(g * H);
    validation::ValidationCase tutorial("wcsph/damBreak3DObstacle", "damBreak3D");
    tutorial.set("system/particleDict", "particleSpacing", "0.055");
    tutorial.set("system/sphDict", "time.endTime", exact(endTime));
    tutorial.generate<3>();
    std::stringstream log;
    wcsph::WcsphSolver<3, kernels::WendlandC2<3>> solver(tutorial.load<3>(), log);
    const std::size_t start = solver.particles().size();
    ASSERT_EQ(validation::run(solver, endTime, endTime, log, [](double, bool) {}), 0) << log.str();
    EXPECT_EQ(solver.particles().size(), start);

    double worstFront = -1e9, leastFront = 1e9;
    for (const auto& row : validation::readRows(tutorial.dir(), "front", "front")) {
        const double t = row[0], travelled = x0 + row[1]; // row[1] = -x of the front
        if (t < 0.1) {
            continue;
        }
        worstFront = std::max(worstFront, travelled / (2.0 * c * t));
        if (t >= 0.3) {
            leastFront = std::min(leastFront, travelled / (2.0 * c * t));
        }
    }
    double worstGauge = 0.0;
    for (const auto& row : validation::readRows(tutorial.dir(), "heights", "elevation")) {
        const double t = row[0];
        if (t < 0.3 || t > 0.45) {
            continue;
        }
        const double ritter = std::pow(2.0 * c + (gaugeX - x0) / t, 2) / (9.0 * g);
        worstGauge = std::max(worstGauge, std::abs(row[4] / ritter - 1.0));
    }
    double arrival = std::nan("");
    for (const auto& row : validation::readRows(tutorial.dir(), "frontFace", "pressure")) {
        if (row[1] > 0.0) { // nan compares false: no water at the sensor yet
            arrival = row[0];
            break;
        }
    }
    std::printf("damBreak3D (dx 0.055 m, %zu particles): front / Ritter's front at most %.3f over "
                "t = 0.1 to 0.5 s, at least %.3f from 0.3 s; H4 against Ritter's rarefaction, t = "
                "0.3 to 0.45 s: "
                "at most %.2f %% off; the water reaches P1 at t = %.3f s\n",
                start, worstFront, leastFront, 100 * worstGauge, arrival);
    validation::recordFigure("damBreak3D", "wcsph.dx=0.055.frontOverRitterMax", worstFront);
    validation::recordFigure("damBreak3D", "wcsph.dx=0.055.frontOverRitterMin", leastFront);
    validation::recordFigure("damBreak3D", "wcsph.dx=0.055.H4RitterError", worstGauge);
    validation::recordFigure("damBreak3D", "wcsph.dx=0.055.P1arrival", arrival);
    EXPECT_LT(worstFront, 1.0);
    EXPECT_LT(worstGauge, 0.12);
    EXPECT_LT(arrival, endTime);
}
