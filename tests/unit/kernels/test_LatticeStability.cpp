// SPDX-License-Identifier: Apache-2.0
// The lattice constants of doc/theory.md §5.4 and §5.5: the gradient moment M (kernels/
// LatticeSum.hpp) and the linear stability of the lattice under pressure (kernels/
// LatticeStability.hpp). Properties, for every kernel of the catalogue in 2D and 3D; the growth
// rates themselves are checked against the solver in the validation test LatticeStability.

#include "KernelTags.hpp"
#include "kernels/Kernels.hpp"
#include "kernels/LatticeStability.hpp"
#include "kernels/LatticeSum.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace sluice::kernels;

namespace {

template <class T>
class LatticeConstants : public ::testing::Test {};
TYPED_TEST_SUITE(LatticeConstants, sluice::kernels::testing::AllKernels);

constexpr double dx = 0.01;

} // namespace

// M is what the SPH gradient sum_b V_b (f_b - f_a) grad_a W_ab of f = x gives on the lattice,
// summed here point by point in another order, and it tends to 1 as the support grows.
TYPED_TEST(LatticeConstants, GradientMomentIsTheLatticeGradientOfALinearField) {
    using K = typename TypeParam::Kernel;
    constexpr int D = TypeParam::dim;
    for (const double ratio : {1.3, 1.39, 2.0}) {
        const K W(ratio * dx);
        const int reach = static_cast<int>(std::ceil(W.supportRadius() / dx));
        double gradient = 0.0; // d/dx of f = x at the origin
        for (int i = reach; i >= -reach; --i) {
            for (int j = reach; j >= -reach; --j) {
                for (int k = D == 3 ? reach : 0; k >= (D == 3 ? -reach : 0); --k) {
                    const double x = i * dx, r = dx * std::sqrt(double(i * i + j * j + k * k));
                    // f_b - f_a = x_b, grad_a W_ab = F(r) (x_a - x_b) = -F(r) x_b
                    gradient += std::pow(dx, D) * x * (-W.F(r) * x);
                }
            }
        }
        EXPECT_NEAR(latticeGradientMoment<D>(W, dx), gradient, 1e-12) << ratio;
    }
    const double wide = latticeGradientMoment<D>(K(3.0 * dx), dx);
    EXPECT_NEAR(wide, 1.0, 2e-3);
}

// Without pressure only sound is left, c0^2 G G^T, which is never negative: no mode grows.
TYPED_TEST(LatticeConstants, NoPressureNoInstability) {
    using K = typename TypeParam::Kernel;
    constexpr int D = TypeParam::dim;
    for (const double ratio : {1.2, 1.3, 1.5, 1.7, 2.0}) {
        EXPECT_EQ(latticeInstability<D>(K(ratio * dx), dx, 0.0, 1000.0, 30.0).growthRate, 0.0)
            << ratio;
    }
}

// Omega scales as P / (rho dx^2) at fixed h/dx when sound is left out, so the rate as
// sqrt(P) / dx; the lattice scale s multiplies Omega.
TYPED_TEST(LatticeConstants, GrowthRateScalesAsSqrtPressureOverSpacing) {
    using K = typename TypeParam::Kernel;
    constexpr int D = TypeParam::dim;
    for (const double ratio : {1.3, 1.5, 1.7}) {
        const auto base = latticeInstability<D>(K(ratio * dx), dx, 1000.0, 1000.0, 0.0);
        if (base.growthRate == 0.0) {
            continue;
        }
        const auto fourP = latticeInstability<D>(K(ratio * dx), dx, 4000.0, 1000.0, 0.0);
        const auto half = latticeInstability<D>(K(ratio * dx / 2), dx / 2, 1000.0, 1000.0, 0.0);
        const auto scaled = latticeInstability<D>(K(ratio * dx), dx, 1000.0, 1000.0, 0.0, 1.21);
        EXPECT_NEAR(fourP.growthRate, 2.0 * base.growthRate, 1e-9 * base.growthRate) << ratio;
        EXPECT_NEAR(half.growthRate, 2.0 * base.growthRate, 1e-6 * base.growthRate) << ratio;
        EXPECT_NEAR(scaled.growthRate, 1.1 * base.growthRate, 1e-9 * base.growthRate) << ratio;
    }
}

// The default: Wendland C2 at h/dx 1.39 is stable in 2D and 3D under any pressure and sound
// speed, 1.3 (the old default) is not, in either.
TEST(LatticeStability, WendlandC2DefaultIsStableAndTheOldOneIsNot) {
    for (const double c0 : {10.0, 30.0, 300.0}) {
        EXPECT_EQ(
            latticeInstability<2>(WendlandC2<2>(1.39 * dx), dx, 4000.0, 1000.0, c0).growthRate,
            0.0);
        EXPECT_EQ(
            latticeInstability<3>(WendlandC2<3>(1.39 * dx), dx, 4000.0, 1000.0, c0).growthRate,
            0.0);
        EXPECT_GT(latticeInstability<2>(WendlandC2<2>(1.3 * dx), dx, 4000.0, 1000.0, c0).growthRate,
                  40.0);
        EXPECT_GT(latticeInstability<3>(WendlandC2<3>(1.3 * dx), dx, 4000.0, 1000.0, c0).growthRate,
                  40.0);
    }
}

// The unstable modes are those sound cannot stiffen: the fastest is transverse at the edge of
// the Brillouin zone (Wendland C2, h/dx 1.3, 2D: k dx = pi along one axis).
TEST(LatticeStability, FastestModeIsAtTheZoneEdge) {
    const auto mode = latticeInstability<2>(WendlandC2<2>(1.3 * dx), dx, 4000.0, 1000.0, 28.0);
    EXPECT_NEAR(mode.wavevector.maxCoeff() * dx / M_PI, 1.0, 1e-12);
    EXPECT_NEAR(mode.wavevector.minCoeff(), 0.0, 1e-12);
}

// mu_max of IISPH's Jacobi sweep (doc/theory.md §10.3): a property of the kernel and h/dx alone,
// linear in the gradient scale, at most the Cauchy-Schwarz bound (sum_b |grad W_b|)^2 /
// sum_b |grad W_b|^2 and above 1 (the mode at the zone's diagonal adds several neighbours in
// phase), and growing with the support (more neighbours act in phase on the slow modes).
TYPED_TEST(LatticeConstants, JacobiSpectralRadiusIsALatticePropertyBelowItsBound) {
    using K = typename TypeParam::Kernel;
    constexpr int D = TypeParam::dim;
    double last = 0.0;
    for (const double ratio : {1.3, 1.39, 1.5, 2.0}) {
        const K W(ratio * dx);
        const double mu = latticeJacobiSpectralRadius<D>(W, dx);
        EXPECT_NEAR(latticeJacobiSpectralRadius<D>(K(ratio * dx / 4), dx / 4), mu, 1e-9 * mu);
        EXPECT_NEAR(latticeJacobiSpectralRadius<D>(W, dx, 1.02), 1.02 * mu, 1e-9 * mu);
        double sum = 0.0, squares = 0.0;
        for (const auto& x : latticePoints<D>(W.supportRadius(), dx)) {
            sum += std::abs(W.F(x.norm())) * x.norm();
            squares += std::pow(W.F(x.norm()) * x.norm(), 2);
        }
        EXPECT_LE(mu, sum * sum / squares) << ratio;
        EXPECT_GT(mu, 1.0) << ratio;
        EXPECT_GT(mu, last) << ratio;
        last = mu;
    }
}

// Wendland C2 at the default h/dx 1.39, against a separate evaluation of mu(k) on a 41 x 41 (2D)
// and 17^3 (3D) grid of the zone: 2.904 and 5.011, so the relaxation 0.5 of Ihmsen et al.
// (2014) is inside the 2D bound 0.69 and outside the 3D one, 0.40, as the solver found.
TEST(LatticeJacobi, WendlandC2AtTheDefaultRatio) {
    EXPECT_NEAR(latticeJacobiSpectralRadius<2>(WendlandC2<2>(1.39 * dx), dx), 2.904, 0.01);
    EXPECT_NEAR(latticeJacobiSpectralRadius<3>(WendlandC2<3>(1.39 * dx), dx), 5.011, 0.03);
}
