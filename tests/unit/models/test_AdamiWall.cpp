// SPDX-License-Identifier: Apache-2.0
// Adami et al.'s wall pressure for an accelerating wall: with the fluid at rest above a wall
// particle and zero fluid pressure, p_w = (g - a_w) . sum_f rho_f r_wf W_wf / sum_f W_wf, so a
// wall accelerating upward at a carries (g + a) / g times the pressure of a wall at rest.

#include "kernels/WendlandC2.hpp"
#include "models/boundary/AdamiWall.hpp"

#include <gtest/gtest.h>

using namespace sluice;

TEST(AdamiWall, AnAcceleratingWallBalancesGravityMinusItsAcceleration) {
    const double dx = 0.01, g = 9.81, a = 4.0;
    particles::ParticleSet<2> set;
    set.add(Eigen::Vector2d(0, -0.5 * dx), Eigen::Vector2d::Zero(), 1000, 0, 0.1,
            particles::Kind::movingWall, 0);
    std::int64_t id = 1;
    for (int j = 0; j < 4; ++j) {
        for (int i = -4; i <= 4; ++i) {
            set.add(Eigen::Vector2d(i * dx, (j + 0.5) * dx), Eigen::Vector2d::Zero(), 1000, 0, 0.1,
                    particles::Kind::fluid, id++);
        }
    }
    const kernels::WendlandC2<2> W(1.3 * dx);
    particles::NeighbourSearch<2> search(W.supportRadius());
    search.findNeighbours(set.position, set.kind);
    const eos::TaitEquationOfState eos(1000, 20, 7, 0);
    std::vector<Eigen::Vector2d> viscous(set.size(), Eigen::Vector2d::Zero());
    const models::AdamiWall<2, kernels::WendlandC2<2>> wall;
    models::WallState<2> atRest{set, viscous, search, eos, Eigen::Vector2d(0, -g), 0.0};
    wall.update(atRest, W);
    const double restPressure = set.pressure[0];
    std::vector<Eigen::Vector2d> acceleration(set.size(), Eigen::Vector2d::Zero());
    acceleration[0] = Eigen::Vector2d(0, a);
    models::WallState<2> accelerating{set, viscous,      search, eos, Eigen::Vector2d(0, -g),
                                      0.0, &acceleration};
    wall.update(accelerating, W);
    EXPECT_GT(restPressure, 0.0);
    EXPECT_NEAR(set.pressure[0] / restPressure, (g + a) / g, 1e-12);
}
