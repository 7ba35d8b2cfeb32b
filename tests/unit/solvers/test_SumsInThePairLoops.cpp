// SPDX-License-Identifier: Apache-2.0
// The sums that solvers form in pair loops of their own steps instead of in loops of the model's
// own, at the same positions and densities:
// - Sun et al.'s shift sums, in WCSPH's acceleration loop (solvers/wcsph/computeAcceleration.hpp)
//   and IISPH's non-pressure loop (solvers/iisph/nonPressureAcceleration.hpp), with
//   models/corrections/SunParticleShifting.hpp's addPair and finish: each must move every
//   particle as the model's own loop does, on a jittered block of water on three rows of wall
//   particles with a free surface on top (so that inside, near-surface and surface particles,
//   and wall neighbours, all occur);
// - the rows of the implicit viscous step (solvers/common/ImplicitViscosity.hpp, ImplicitRows), in
//   WCSPH's acceleration loop and IISPH's non-pressure loop: the solve must give the velocities
//   of ImplicitViscosity::solve, which forms them itself, with fixed and with mirrored walls;
// - the closed-form smallest eigenvalue the shift classifies particles by agrees with Eigen's
//   iterative solver.

#include "kernels/WendlandC2.hpp"
#include "models/corrections/ParticleShifting.hpp"
#include "models/viscosity/MorrisViscosity.hpp"
#include "models/viscosity/NoViscosity.hpp"
#include "solvers/iisph/nonPressureAcceleration.hpp"
#include "solvers/wcsph/computeAcceleration.hpp"

#include <gtest/gtest.h>

#include <numbers>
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
    const auto result = shifting.move(fused, search, W, dx, mach, scratch);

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

TEST(SumsInThePairLoops, WcsphAccelerationLoopMovesEveryParticleAsTheShiftsOwnLoop) {
    expectTheSameShift([](const particles::ParticleSet<2>& set,
                          const particles::NeighbourSearch<2>& search,
                          models::ShiftScratch<2>& scratch) {
        const std::vector<double> pOverRho2(set.size(), 1e-3);
        const wcsph::AccelerationInputs<2> in{
            set, search, set.velocity, pOverRho2, {}, 1e-6, models::SymmetricPressureGradient{}};
        std::vector<Eigen::Vector2d> acceleration(set.size());
        const models::MonaghanTensileCorrection noTension(4.0, 0.0, 0.0, W.W(dx));
        wcsph::computeAcceleration<2>(in, W, models::NoViscosity{}, noTension, shifting, scratch,
                                      solvers::NoImplicitRows{}, Eigen::Vector2d(0.0, -9.81),
                                      acceleration);
    });
}

TEST(SumsInThePairLoops, IisphNonPressureLoopMovesEveryParticleAsTheShiftsOwnLoop) {
    expectTheSameShift([](const particles::ParticleSet<2>& set,
                          const particles::NeighbourSearch<2>& search,
                          models::ShiftScratch<2>& scratch) {
        iisph::PairKernels<2> kernels;
        iisph::computePairKernels(set, search, W, kernels);
        iisph::WallExtrapolation walls;
        walls.sumW.assign(set.size(), 1.0);
        std::vector<Eigen::Vector2d> viscousVelocity(set.size()), acceleration(set.size());
        iisph::nonPressureAcceleration(set, search, kernels, walls, W, models::NoViscosity{},
                                       shifting, scratch, solvers::NoImplicitRows{},
                                       Eigen::Vector2d(0.0, -9.81), viscousVelocity, acceleration);
    });
}

namespace {

/// A velocity field with shear everywhere: v = U (sin(k y) + 0.3 cos(k x), 0.2 sin(k x)).
void setShear(particles::ParticleSet<2>& set) {
    const double k = 2.0 * std::numbers::pi / (24 * dx);
    for (auto i = 0u; i < set.size(); ++i) {
        const auto& x = set.position[i];
        set.velocity[i] = Eigen::Vector2d(std::sin(k * x.y()) + 0.3 * std::cos(k * x.x()),
                                          0.2 * std::sin(k * x.x()));
    }
}

/// The implicit viscous step by ImplicitViscosity::solve, then with its rows formed by
/// `formRows` (a solver's pair loop with ImplicitRows) and solveRows: the same velocities.
template <class FormRows>
void expectTheSameViscousStep(solvers::ImplicitViscosity<2>::WallVelocity walls,
                              FormRows formRows) {
    const models::MorrisViscosity model(1.0, 0.01 * dx * dx, 4.963);
    const double dt = 2.0 * dx * dx / 1e-3; // nu dt / dx^2 = 2, past the explicit limit
    auto own = waterOnAFloor();
    setShear(own);
    auto fused = own;
    const auto vStar = own.velocity;
    const std::vector<Eigen::Vector2d> wallVelocity(own.size(), Eigen::Vector2d(0.1, 0.0));
    particles::NeighbourSearch<2> search(W.supportRadius(), periodicInX());
    search.findNeighbours(own.position, own.kind);

    solvers::ImplicitViscosity<2> ownSolve({1e-10, 500});
    const auto expected = ownSolve.solve(own, search, W, model, walls, wallVelocity, dt);

    solvers::ImplicitViscosity<2> solve({1e-10, 500});
    solve.prepareRows(fused, search, W, walls, wallVelocity);
    formRows(fused, search, solvers::ImplicitRows<2, models::MorrisViscosity>{solve, model, fused});
    const auto result = solve.solveRows(fused, search, model, walls, dt);

    std::printf("%s walls: %d and %d iterations, residual %.2e and %.2e\n",
                walls == solvers::ImplicitViscosity<2>::WallVelocity::fixed ? "fixed" : "mirrored",
                expected.iterations, result.iterations, expected.residual, result.residual);
    EXPECT_TRUE(expected.converged);
    EXPECT_TRUE(result.converged);
    EXPECT_GT(expected.iterations, 3);
    double largestDifference = 0.0, largestChange = 0.0;
    for (std::size_t i = 0; i < own.size(); ++i) {
        largestDifference =
            std::max(largestDifference, (fused.velocity[i] - own.velocity[i]).norm());
        largestChange = std::max(largestChange, (own.velocity[i] - vStar[i]).norm());
    }
    std::printf("largest change of a velocity %.3e m/s, largest difference %.3e m/s\n",
                largestChange, largestDifference);
    EXPECT_GT(largestChange, 0.01); // the step does change the velocities
    // Both solves stop at a relative residual of 1e-10; their rows differ at round-off.
    EXPECT_LT(largestDifference, 1e-8);
}

/// computeAcceleration with the rows, as WCSPH forms them.
void wcsphRows(const particles::ParticleSet<2>& set, const particles::NeighbourSearch<2>& search,
               const solvers::ImplicitRows<2, models::MorrisViscosity>& rows) {
    const std::vector<double> pOverRho2(set.size(), 1e-3);
    const wcsph::AccelerationInputs<2> in{
        set, search, set.velocity, pOverRho2, {}, 1e-6, models::SymmetricPressureGradient{}};
    std::vector<Eigen::Vector2d> acceleration(set.size());
    models::ShiftScratch<2> scratch;
    const models::MonaghanTensileCorrection noTension(4.0, 0.0, 0.0, W.W(dx));
    wcsph::computeAcceleration<2>(in, W, models::NoViscosity{}, noTension, models::NoShifting{},
                                  scratch, rows, Eigen::Vector2d(0.0, -9.81), acceleration);
}

/// nonPressureAcceleration with the rows, as IISPH forms them.
void iisphRows(const particles::ParticleSet<2>& set, const particles::NeighbourSearch<2>& search,
               const solvers::ImplicitRows<2, models::MorrisViscosity>& rows) {
    iisph::PairKernels<2> kernels;
    iisph::computePairKernels(set, search, W, kernels);
    iisph::WallExtrapolation walls;
    walls.sumW.assign(set.size(), 1.0);
    std::vector<Eigen::Vector2d> viscousVelocity(set.size()), acceleration(set.size());
    models::ShiftScratch<2> scratch;
    iisph::nonPressureAcceleration(set, search, kernels, walls, W, models::NoViscosity{},
                                   models::NoShifting{}, scratch, rows, Eigen::Vector2d(0.0, -9.81),
                                   viscousVelocity, acceleration);
}

} // namespace

TEST(SumsInThePairLoops, WcsphAccelerationLoopFormsTheImplicitViscousRowsWithFixedWalls) {
    expectTheSameViscousStep(solvers::ImplicitViscosity<2>::WallVelocity::fixed, wcsphRows);
}

TEST(SumsInThePairLoops, WcsphAccelerationLoopFormsTheImplicitViscousRowsWithMirroredWalls) {
    expectTheSameViscousStep(solvers::ImplicitViscosity<2>::WallVelocity::mirrored, wcsphRows);
}

TEST(SumsInThePairLoops, IisphNonPressureLoopFormsTheImplicitViscousRows) {
    expectTheSameViscousStep(solvers::ImplicitViscosity<2>::WallVelocity::mirrored, iisphRows);
}

TEST(SumsInThePairLoops, ClosedFormEigenvalueAgreesWithTheIterativeSolver) {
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
