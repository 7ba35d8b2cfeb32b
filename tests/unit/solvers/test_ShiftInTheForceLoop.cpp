// SPDX-License-Identifier: Apache-2.0
// WCSPH forms Sun et al.'s shift sums in its acceleration loop
// (solvers/wcsph/computeAcceleration.hpp) and IISPH in its non-pressure loop
// (solvers/iisph/nonPressureAcceleration.hpp), with models/corrections/SunParticleShifting.hpp's
// addPair and finish, instead of a pair loop of the shift's own. Each must move every particle as
// that loop does: a jittered block of water on three rows of wall particles, with a free surface
// on top, so that inside, near-surface and surface particles, and wall neighbours, all occur.
// Also: the closed-form smallest eigenvalue the shift classifies particles by agrees with Eigen's
// iterative solver.

#include "kernels/WendlandC2.hpp"
#include "models/corrections/ParticleShifting.hpp"
#include "models/viscosity/NoViscosity.hpp"
#include "solvers/iisph/nonPressureAcceleration.hpp"
#include "solvers/wcsph/computeAcceleration.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace sluice;

namespace {

constexpr double dx = 0.01;

particles::ParticleSet<2> waterOnAFloor() {
    particles::ParticleSet<2> set;
    std::mt19937 random(5);
    std::uniform_real_distribution<double> u(-0.15, 0.15);
    std::int64_t id = 0;
    for (int j = -3; j < 12; ++j) {
        for (int i = 0; i < 24; ++i) {
            const bool wall = j < 0;
            const double jitter = wall ? 0.0 : 1.0;
            const Eigen::Vector2d x((i + 0.5 + jitter * u(random)) * dx,
                                    (j + 0.5 + jitter * u(random)) * dx);
            // Densities a few per mille apart, so that the volumes V_b differ.
            const double rho = 1000.0 * (1.0 + 0.004 * u(random));
            set.add(x, Eigen::Vector2d::Zero(), rho, 0.0, 1000.0 * dx * dx,
                    wall ? particles::Kind::wall : particles::Kind::fluid, id++);
        }
    }
    return set;
}

particles::PeriodicDomain<2> periodicInX() {
    particles::PeriodicDomain<2> d;
    d.min = Eigen::Vector2d(0.0, -1.0);
    d.max = Eigen::Vector2d(24 * dx, 1.0);
    d.periodic = {true, false};
    return d;
}

const kernels::WendlandC2<2> W(1.3 * dx);
const models::SunParticleShifting shifting({1.0, 0.55, 0.9});
constexpr double mach = 0.01;

/// The shift of waterOnAFloor() by the model's own pair loop, then by `formSums` (a solver's
/// loop calling prepare, addPair and finish) and move(): both must move every particle alike.
template <class FormSums>
void expectTheSameShift(FormSums formSums) {
    auto own = waterOnAFloor();
    auto fused = own;
    particles::NeighbourSearch<2> search(W.supportRadius(), periodicInX());
    search.findNeighbours(own.position, own.kind);
    models::ShiftScratch<2> ownScratch;
    const auto expected = shifting.shift(own, search, W, dx, mach, ownScratch);

    models::ShiftScratch<2> scratch;
    shifting.prepare(fused, W, dx, scratch);
    formSums(fused, search, scratch);
    const auto result = shifting.move(fused, W.h(), dx, mach, scratch);

    std::printf("%ld surface and %ld near-surface particles of %zu; largest shift %.3e dx\n",
                expected.surface, expected.nearSurface, own.size(), expected.largestShift / dx);
    EXPECT_GE(expected.surface, 12);     // most of the top row
    EXPECT_GE(expected.nearSurface, 24); // about the next two rows
    EXPECT_GT(expected.largestShift, 1e-3 * dx);
    EXPECT_EQ(result.surface, expected.surface);
    EXPECT_EQ(result.nearSurface, expected.nearSurface);
    EXPECT_NEAR(result.largestShift, expected.largestShift, 1e-12 * expected.largestShift);
    double largestDifference = 0.0;
    for (std::size_t i = 0; i < own.size(); ++i) {
        largestDifference =
            std::max(largestDifference, (fused.position[i] - own.position[i]).norm());
    }
    // A billionth of the largest shift: far above the positions' rounding (1e-17 m here), far
    // below what a term missing from either loop would change.
    EXPECT_LT(largestDifference, 1e-9 * expected.largestShift);
}

} // namespace

TEST(ShiftInTheForceLoop, WcsphAccelerationLoopMovesEveryParticleAsTheShiftsOwnLoop) {
    expectTheSameShift([](const particles::ParticleSet<2>& set,
                          const particles::NeighbourSearch<2>& search,
                          models::ShiftScratch<2>& scratch) {
        const std::vector<double> pOverRho2(set.size(), 1e-3);
        const wcsph::AccelerationInputs<2> in{
            set, search, set.velocity, pOverRho2, {}, 1e-6, models::SymmetricPressureGradient{}};
        std::vector<Eigen::Vector2d> acceleration(set.size());
        const models::MonaghanTensileCorrection noTension(4.0, 0.0, 0.0, W.W(dx));
        wcsph::computeAcceleration<2>(in, W, models::NoViscosity{}, noTension, shifting, scratch,
                                      Eigen::Vector2d(0.0, -9.81), acceleration);
    });
}

TEST(ShiftInTheForceLoop, IisphNonPressureLoopMovesEveryParticleAsTheShiftsOwnLoop) {
    expectTheSameShift([](const particles::ParticleSet<2>& set,
                          const particles::NeighbourSearch<2>& search,
                          models::ShiftScratch<2>& scratch) {
        iisph::PairKernels<2> kernels;
        iisph::computePairKernels(set, search, W, kernels);
        iisph::WallExtrapolation walls;
        walls.sumW.assign(set.size(), 1.0);
        std::vector<Eigen::Vector2d> viscousVelocity(set.size()), acceleration(set.size());
        iisph::nonPressureAcceleration(set, search, kernels, walls, W, models::NoViscosity{},
                                       shifting, scratch, Eigen::Vector2d(0.0, -9.81),
                                       viscousVelocity, acceleration);
    });
}

TEST(ShiftInTheForceLoop, ClosedFormEigenvalueAgreesWithTheIterativeSolver) {
    std::mt19937 random(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 1000; ++k) {
        Eigen::Matrix2d A = Eigen::Matrix2d::NullaryExpr([&] { return u(random); });
        Eigen::Matrix3d B = Eigen::Matrix3d::NullaryExpr([&] { return u(random); });
        const Eigen::Matrix2d M2 = 0.5 * (A + A.transpose());
        const Eigen::Matrix3d M3 = 0.5 * (B + B.transpose());
        EXPECT_NEAR(models::smallestEigenvalue<2>(M2),
                    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(M2).eigenvalues().minCoeff(),
                    1e-13);
        EXPECT_NEAR(models::smallestEigenvalue<3>(M3),
                    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(M3).eigenvalues().minCoeff(),
                    1e-12);
    }
}
