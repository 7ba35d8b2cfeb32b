// SPDX-License-Identifier: Apache-2.0
// Adami et al.'s wall pressure for an accelerating wall: with the fluid at rest above a wall
// particle and zero fluid pressure, p_w = (g - a_w) . sum_f rho_f r_wf W_wf / sum_f W_wf, so a
// wall accelerating upward at a carries (g + a) / g times the pressure of a wall at rest.
// A wall never pulls its fluid neighbours (doc/theory.md §7.2): with P = p + p_bg, P_w is at
// least -min_f P_f where every P_f is positive (so no pair's P_f + P_w is negative, and the
// hydrostatic extrapolation above the water's level is kept where its pairs balance), and at
// least zero where a fluid neighbour is in tension; rho_w is the Tait density of p_w.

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

namespace {

/// A wall particle at x = -dx / 2 and height wallY beside a block of fluid 4 dx wide whose rows
/// stand at y = 0, dx, ..., topRow dx, every fluid particle at pressure p.
particles::ParticleSet<2> wallBeside(double dx, double wallY, int topRow, double p) {
    particles::ParticleSet<2> set;
    set.add(Eigen::Vector2d(-0.5 * dx, wallY), Eigen::Vector2d::Zero(), 1000, 0, 0.1,
            particles::Kind::wall, 0);
    std::int64_t id = 1;
    for (int j = 0; j <= topRow; ++j) {
        for (int i = 0; i < 4; ++i) {
            set.add(Eigen::Vector2d((i + 0.5) * dx, j * dx), Eigen::Vector2d::Zero(), 1000, p, 0.1,
                    particles::Kind::fluid, id++);
        }
    }
    return set;
}

struct WallResult {
    double extrapolated; ///< Adami's extrapolation before the bound [Pa]
    double pressure;     ///< p_w after AdamiWall::update [Pa]
};

WallResult update(particles::ParticleSet<2> set, double g, double background) {
    const double dx = 0.01;
    const kernels::WendlandC2<2> W(1.39 * dx);
    particles::NeighbourSearch<2> search(W.supportRadius());
    search.findNeighbours(set.position, set.kind);
    const eos::TaitEquationOfState eos(1000, 20, 7, background);
    std::vector<Eigen::Vector2d> viscous(set.size(), Eigen::Vector2d::Zero());
    const auto sums = models::adamiSums(set, search, W, set.pressure, viscous, 0);
    const double extrapolated = sums.wallPressure(Eigen::Vector2d(0, -g));
    models::WallState<2> state{set, viscous, search, eos, Eigen::Vector2d(0, -g), 0.0};
    models::AdamiWall<2, kernels::WendlandC2<2>>().update(state, W);
    EXPECT_DOUBLE_EQ(set.density[0], eos.density(set.pressure[0]));
    return {extrapolated, set.pressure[0]};
}

} // namespace

TEST(AdamiWall, AWallAboveTheWaterLevelDoesNotPullTheWater) {
    // Two spacings above the top row, the water at zero (gauge) pressure: the gravity term
    // extrapolates about -rho g 2 dx. The wall's absolute pressure is held at -P_f = -p_bg.
    const double dx = 0.01;
    for (const double background : {0.0, 50.0}) {
        const auto r = update(wallBeside(dx, 7 * dx, 5, 0.0), 9.81, background);
        EXPECT_LT(r.extrapolated, -2.0 * background - 40.0) << "the case must pull unbounded";
        EXPECT_DOUBLE_EQ(r.pressure + background, -background);
    }
}

TEST(AdamiWall, AWallAboveTheWaterLevelKeepsTheExtrapolationWhereItsPairsBalance) {
    // The water at 150 Pa: the extrapolation (about 150 - 196 Pa) is above -150 Pa, so no pair
    // pulls and the wall keeps it.
    const double dx = 0.01;
    const auto r = update(wallBeside(dx, 7 * dx, 5, 150.0), 9.81, 0.0);
    EXPECT_LT(r.extrapolated, 0.0);
    EXPECT_GT(r.extrapolated, -150.0);
    EXPECT_DOUBLE_EQ(r.pressure, r.extrapolated);
}

TEST(AdamiWall, AWallNextToFluidInTensionDoesNotPullIt) {
    // No gravity, the fluid at -300 Pa: the extrapolation is -300 Pa; the wall's absolute
    // pressure is held at zero. With p_bg 500 Pa the fluid's absolute pressure is positive and
    // the extrapolation (absolute 200 Pa) is kept.
    const double dx = 0.01;
    const auto zero = update(wallBeside(dx, 2 * dx, 5, -300.0), 0.0, 0.0);
    EXPECT_NEAR(zero.extrapolated, -300.0, 1e-9);
    EXPECT_DOUBLE_EQ(zero.pressure, 0.0);
    const auto high = update(wallBeside(dx, 2 * dx, 5, -300.0), 0.0, 500.0);
    EXPECT_DOUBLE_EQ(high.pressure, high.extrapolated);
}
