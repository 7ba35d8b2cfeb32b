// SPDX-License-Identifier: Apache-2.0
// MorrisViscosity::latticeMoment, the second moment of Morris's pair term on a square lattice
// (1 for the exact Laplacian): it tends to 1 as the kernel spans more lattice points, eta^2
// lowers it, and the lattice-corrected operator is exact on a quadratic field.

#include "kernels/WendlandC2.hpp"
#include "models/viscosity/MorrisViscosity.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace sluice;

namespace {

double moment(double hOverDx, double eta2Factor) {
    const double dx = 0.01;
    const kernels::WendlandC2<2> W(hOverDx * dx);
    return models::MorrisViscosity::latticeMoment<2>(W, dx, eta2Factor * dx * dx);
}

} // namespace

TEST(MorrisLatticeMoment, TendsToOneAsTheKernelSpansMoreOfTheLattice) {
    double lastError = 1.0;
    for (const double hOverDx : {1.3, 1.5, 2.0, 3.0}) {
        const double error = std::abs(moment(hOverDx, 0.0) - 1.0);
        EXPECT_LT(error, lastError) << "h/dx = " << hOverDx;
        lastError = error;
    }
    EXPECT_LT(lastError, 1e-3);
}

TEST(MorrisLatticeMoment, EtaWeakensTheOperator) {
    EXPECT_LT(moment(1.5, 0.01), moment(1.5, 1e-4));
    EXPECT_LT(moment(1.5, 1e-4), moment(1.5, 0.0));
}

TEST(MorrisLatticeMoment, TheCorrectedOperatorIsExactOnAQuadraticField) {
    // u = x^2 on the lattice: Morris's sum 2 sum_b V_b (u_a - u_b) F r^2 / (r^2 + eta^2) at the
    // origin, divided by the moment, is lap u = 2.
    const double dx = 0.01, eta2 = 0.01 * dx * dx;
    const kernels::WendlandC2<2> W(1.5 * dx);
    double sum = 0.0;
    for (int j = -4; j <= 4; ++j) {
        for (int i = -4; i <= 4; ++i) {
            const double r2 = dx * dx * (i * i + j * j);
            if (r2 > 0.0 && r2 < W.supportRadius() * W.supportRadius()) {
                const double ub = dx * dx * i * i;
                sum += 2.0 * dx * dx * (0.0 - ub) * W.F(std::sqrt(r2)) * r2 / (r2 + eta2);
            }
        }
    }
    EXPECT_NEAR(sum / models::MorrisViscosity::latticeMoment<2>(W, dx, eta2), 2.0, 1e-12);
    EXPECT_GT(std::abs(sum - 2.0), 1e-3); // uncorrected it is not
}
