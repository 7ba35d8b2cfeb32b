// SPDX-License-Identifier: Apache-2.0
// Properties every kernel must have, in 2D and 3D (formulation §4): normalisation, positivity,
// compact support, gradient = derivative, zero gradient sum and partition of unity on a lattice.

#include "KernelTags.hpp"
#include "kernels/Kernels.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

using namespace sluice::kernels;

namespace {

template <class T>
class KernelProperties : public ::testing::Test {};

/// Every kernel of the catalogue, in 2D and 3D: a kernel added to it is tested here unchanged.
using sluice::kernels::testing::AllKernels;
TYPED_TEST_SUITE(KernelProperties, AllKernels);

/// The integral of W over space, by composite 8-point Gauss-Legendre on intervals that never
/// straddle a break point of the piecewise polynomials (q = 1, 2, 3), so the rule is exact up
/// to round-off.
template <class K, int Dim>
double integral(const K& W) {
    static const double node[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                   0.9602898564975363};
    static const double weight[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                     0.1012285362903763};
    const int perUnit = 64;
    const double h = W.h();
    const int intervals = static_cast<int>(std::lround(K::supportFactor)) * perUnit;
    const double width = h / perUnit;
    double sum = 0.0;
    for (int s = 0; s < intervals; ++s) {
        const double mid = (s + 0.5) * width;
        for (int g = 0; g < 4; ++g) {
            for (const double sign : {-1.0, 1.0}) {
                const double r = mid + sign * node[g] * 0.5 * width;
                const double shell =
                    Dim == 2 ? 2.0 * std::numbers::pi * r : 4.0 * std::numbers::pi * r * r;
                sum += weight[g] * 0.5 * width * shell * W.W(r);
            }
        }
    }
    return sum;
}

} // namespace

TYPED_TEST(KernelProperties, IntegratesToOne) {
    using K = typename TypeParam::Kernel;
    for (const double h : {0.013, 1.0, 7.5}) {
        const K W(h);
        const double error = std::abs(integral<K, TypeParam::dim>(W) - 1.0);
        std::printf("%s %dD h=%g: |integral - 1| = %.2e\n", K::name, TypeParam::dim, h, error);
        EXPECT_LT(error, 1e-8);
    }
}

TYPED_TEST(KernelProperties, NonNegativeWithCompactSupport) {
    using K = typename TypeParam::Kernel;
    const K W(0.5);
    const double R = W.supportRadius();
    EXPECT_DOUBLE_EQ(R, K::supportFactor * 0.5);
    for (int i = 0; i <= 2000; ++i) {
        const double r = 1.5 * R * i / 2000.0;
        EXPECT_GE(W.W(r), 0.0) << "r = " << r;
        EXPECT_LE(W.F(r), 0.0) << "W must not increase with r; r = " << r;
        if (r >= R) {
            EXPECT_EQ(W.W(r), 0.0) << "r = " << r;
            EXPECT_EQ(W.F(r), 0.0) << "r = " << r;
        }
    }
    EXPECT_GT(W.W(0.999 * R), 0.0);
    EXPECT_GT(W.W(0.0), W.W(0.5 * R));
}

TYPED_TEST(KernelProperties, GradientIsFiniteDifferenceOfW) {
    using K = typename TypeParam::Kernel;
    constexpr int D = TypeParam::dim;
    using Vec = Eigen::Matrix<double, D, 1>;
    const K W(0.1);
    const double eps = 1e-6 * W.h();
    double worst = 0.0;
    for (int i = 1; i < 400; ++i) {
        const double r = W.supportRadius() * i / 400.0;
        Vec direction = Vec::Ones().normalized();
        direction[0] *= -0.6; // not along a lattice axis
        direction.normalize();
        const Vec x = r * direction;
        const Vec grad = W.F(r) * x;
        for (int k = 0; k < D; ++k) {
            Vec xp = x;
            Vec xm = x;
            xp[k] += eps;
            xm[k] -= eps;
            const double fd = (W.W(xp.norm()) - W.W(xm.norm())) / (2.0 * eps);
            const double scale = W.W(0.0) / W.h();
            worst = std::max(worst, std::abs(fd - grad[k]) / scale);
        }
    }
    std::printf("%s %dD: max |grad W - finite difference| / (W(0)/h) = %.2e\n", K::name, D, worst);
    EXPECT_LT(worst, 1e-6);
}

/// Lattice sums around a lattice site at spacing dx with h = 1.3 dx.
template <class K, int D>
struct LatticeSums {
    double unity = 0.0;                                                         ///< sum V W
    Eigen::Matrix<double, D, 1> gradient = Eigen::Matrix<double, D, 1>::Zero(); ///< sum V grad W
    Eigen::Matrix<double, D, D> moment =
        Eigen::Matrix<double, D, D>::Zero(); ///< sum V (x_b - x_a) grad W^T
};

template <class K, int D>
LatticeSums<K, D> latticeSums(double dx, double hRatio, const Eigen::Matrix<double, D, 1>& centre) {
    const K W(hRatio * dx);
    const int n = static_cast<int>(std::ceil(W.supportRadius() / dx)) + 2;
    const double V = std::pow(dx, D);
    LatticeSums<K, D> s;
    const int nz = D == 3 ? n : 0;
    for (int k = -nz; k <= nz; ++k) {
        for (int j = -n; j <= n; ++j) {
            for (int i = -n; i <= n; ++i) {
                Eigen::Matrix<double, D, 1> xb;
                xb[0] = i * dx;
                xb[1] = j * dx;
                if constexpr (D == 3) {
                    xb[2] = k * dx;
                }
                const Eigen::Matrix<double, D, 1> rab = centre - xb;
                const double r = rab.norm();
                const Eigen::Matrix<double, D, 1> grad = W.F(r) * rab;
                s.unity += V * W.W(r);
                s.gradient += V * grad;
                s.moment += V * (xb - centre) * grad.transpose();
            }
        }
    }
    return s;
}

TYPED_TEST(KernelProperties, GradientSumsToZeroOnFullLattice) {
    using K = typename TypeParam::Kernel;
    constexpr int D = TypeParam::dim;
    const double dx = 0.02;
    const auto s = latticeSums<K, D>(dx, 1.3, Eigen::Matrix<double, D, 1>::Zero());
    const double scale = K(1.3 * dx).W(0.0) * std::pow(dx, D) / dx; // one neighbour's size
    std::printf("%s %dD: |sum V grad W| = %.2e (relative to W(0) V / dx)\n", K::name, D,
                s.gradient.norm() / scale);
    EXPECT_LT(s.gradient.norm() / scale, 1e-12);
    // The first moment is minus the identity to within the lattice error: sum V (x_b - x_a)
    // grad_a W^T = +I in the continuum; state how close the lattice comes.
    const double momentError =
        (s.moment - Eigen::Matrix<double, D, D>::Identity()).cwiseAbs().maxCoeff();
    std::printf("%s %dD: max |sum V (x_b - x_a) grad W^T - I| = %.2e\n", K::name, D, momentError);
    EXPECT_LT(momentError, 0.05);
}

TYPED_TEST(KernelProperties, PartitionOfUnityAtHOverDx13) {
    using K = typename TypeParam::Kernel;
    constexpr int D = TypeParam::dim;
    const double dx = 0.02;
    double worst = 0.0;
    // At a lattice site and at points between sites.
    for (const double offset : {0.0, 0.25, 0.5}) {
        const auto s =
            latticeSums<K, D>(dx, 1.3, Eigen::Matrix<double, D, 1>::Constant(offset * dx));
        worst = std::max(worst, std::abs(s.unity - 1.0));
    }
    std::printf("%s %dD: h/dx = 1.3, max |sum V W - 1| = %.2e\n", K::name, D, worst);
    EXPECT_LT(worst, 0.02);
}

TEST(KernelSelection, NamesMapToTypesAndSupport) {
    EXPECT_EQ(kernelNames(), (std::vector<std::string>{"cubicSpline", "wendlandC2", "quinticSpline",
                                                       "wendlandC4"}));
    EXPECT_DOUBLE_EQ(supportFactor("quinticSpline"), 3.0);
    EXPECT_DOUBLE_EQ(supportFactor("wendlandC2"), 2.0);
    EXPECT_DOUBLE_EQ(supportFactor("wendlandC4"), 2.0);
    EXPECT_THROW(supportFactor("gaussian"), sluice::core::UnknownNameError);
    const double w = withKernel<3>("wendlandC2", 0.1, [](const auto& W) { return W.W(0.0); });
    EXPECT_DOUBLE_EQ(w, WendlandC2<3>(0.1).W(0.0));
    const std::string name =
        withKernel<2>("wendlandC4", 0.1, []<class K>(const K&) { return std::string(K::name); });
    EXPECT_EQ(name, "wendlandC4");
    EXPECT_THROW(withKernel<2>("gaussian", 0.1, [](const auto& W) { return W.W(0.0); }),
                 sluice::core::UnknownNameError);
}

TEST(WendlandC4, ValuesAgainstTheFormula) {
    // W(q) = alpha (1 - q/2)^6 (35/12 q^2 + 3 q + 1), by hand at q = 0, 1 and 1.5 with h = 1:
    // 2D alpha = 9 / (4 pi), 3D alpha = 495 / (256 pi).
    const double a2 = 9.0 / (4.0 * std::numbers::pi);
    const double a3 = 495.0 / (256.0 * std::numbers::pi);
    const WendlandC4<2> w2(1.0);
    const WendlandC4<3> w3(1.0);
    EXPECT_NEAR(w2.W(0.0), a2, 1e-15);
    EXPECT_NEAR(w2.W(1.0), a2 * std::pow(0.5, 6) * (35.0 / 12.0 + 4.0), 1e-15);
    EXPECT_NEAR(w3.W(1.5), a3 * std::pow(0.25, 6) * (35.0 / 12.0 * 2.25 + 5.5), 1e-15);
    EXPECT_EQ(w3.W(2.0), 0.0);
    // dW/dq = -7/3 alpha q (5 q + 2) (1 - q/2)^5 at q = 1.
    EXPECT_NEAR(w2.dWdr(1.0), -7.0 / 3.0 * a2 * 7.0 * std::pow(0.5, 5), 1e-14);
}
