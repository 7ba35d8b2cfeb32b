// SPDX-License-Identifier: Apache-2.0
// Moving-wall motion laws (models/boundary/WallMotion.hpp): the displacement is the exact
// integral of the velocity (steps of any size add up to the same motion), the velocity is the
// derivative of the displacement, a table holds its end values, and bad tables are errors.

#include "core/InputError.hpp"
#include "models/boundary/WallMotion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using sluice::core::Dictionary;
using sluice::models::WallMotion;

namespace {

WallMotion motion(const std::string& yaml) {
    return WallMotion::fromRegion(Dictionary::fromString(yaml, "particleDict"), 2);
}

/// x(t1) - x(t0) in n equal steps.
Eigen::Vector3d stepped(const WallMotion& m, double t0, double t1, int n) {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int k = 0; k < n; ++k) {
        x += m.displacement(t0 + (t1 - t0) * k / n, t0 + (t1 - t0) * (k + 1) / n);
    }
    return x;
}

void checkDerivative(const WallMotion& m, double t) {
    const double h = 1e-6;
    const Eigen::Vector3d fd = m.displacement(t - h, t + h) / (2 * h);
    EXPECT_NEAR((fd - m.velocity(t)).norm(), 0.0, 1e-6 * (1.0 + m.velocity(t).norm())) << t;
}

} // namespace

TEST(WallMotion, ConstantIsTheRegionVelocity) {
    const auto m = motion("name: plate\nkind: movingWall\nvelocity: [2, 1]\n");
    EXPECT_EQ(m.velocity(3.0), Eigen::Vector3d(2, 1, 0));
    EXPECT_NEAR((m.displacement(1.0, 1.5) - Eigen::Vector3d(1, 0.5, 0)).norm(), 0.0, 1e-15);
}

TEST(WallMotion, SinusoidMovesByItsExactDisplacement) {
    const auto m = motion("name: paddle\nkind: movingWall\nmotion: {type: sinusoid, amplitude: "
                          "[0.05, 0], frequency: 0.8, phase: 0.3}\n");
    const double w = 2 * std::numbers::pi * 0.8;
    const Eigen::Vector3d exact(0.05 * (std::sin(w * 2.7 + 0.3) - std::sin(0.3)), 0, 0);
    for (const int n : {1, 7, 1000}) {
        EXPECT_NEAR((stepped(m, 0.0, 2.7, n) - exact).norm(), 0.0, 1e-14) << n << " steps";
    }
    EXPECT_NEAR(m.velocity(0.0).x(), 0.05 * w * std::cos(0.3), 1e-15);
    for (const double t : {0.0, 0.4, 1.1, 2.5}) {
        checkDerivative(m, t);
    }
}

TEST(WallMotion, TableIsPiecewiseLinearAndHeldAtItsEnds) {
    const auto m = motion("name: gate\nkind: movingWall\nmotion: {type: table, times: [0, 0.1, "
                          "0.3], velocities: [[0, 0], [0, 1.5], [1, 1.5]]}\n");
    EXPECT_NEAR((m.velocity(0.05) - Eigen::Vector3d(0, 0.75, 0)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((m.velocity(0.2) - Eigen::Vector3d(0.5, 1.5, 0)).norm(), 0.0, 1e-15);
    EXPECT_EQ(m.velocity(5.0), Eigen::Vector3d(1, 1.5, 0));
    EXPECT_EQ(m.velocity(-1.0), Eigen::Vector3d(0, 0, 0));
    // Exact integral to t = 0.5: 0.1 * 0.75 (y) + 0.2 * (0.5 x, 1.5 y) + 0.2 * (1, 1.5).
    const Eigen::Vector3d exact(0.2 * 0.5 + 0.2 * 1.0, 0.1 * 0.75 + 0.2 * 1.5 + 0.2 * 1.5, 0);
    for (const int n : {1, 3, 997}) {
        EXPECT_NEAR((stepped(m, 0.0, 0.5, n) - exact).norm(), 0.0, 1e-14) << n << " steps";
    }
    for (const double t : {0.05, 0.17, 0.25, 0.4}) {
        checkDerivative(m, t);
    }
}

TEST(WallMotion, BadTablesAreErrorsAtTheirLine) {
    EXPECT_THROW(motion("name: g\nkind: movingWall\nmotion: {type: table, times: [0, 1], "
                        "velocities: [[0, 0]]}\n"),
                 sluice::core::InputError);
    EXPECT_THROW(motion("name: g\nkind: movingWall\nmotion: {type: table, times: [1, 0], "
                        "velocities: [[0, 0], [1, 0]]}\n"),
                 sluice::core::InputError);
    EXPECT_THROW(motion("name: g\nkind: movingWall\nmotion: {type: wave}\n"),
                 sluice::core::InputError);
}
