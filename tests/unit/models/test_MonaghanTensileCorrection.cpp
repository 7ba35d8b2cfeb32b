// SPDX-License-Identifier: Apache-2.0
// models::MonaghanTensileCorrection, Monaghan's (2000) artificial pressure, seed Eqs. 3-14..3-18
// (formulation §2.5-2.8, doc/theory.md §5.3):
//
//   f_ab = W(r_ab) / W(dx)                                      (3-14)
//   tensile term = R_ab f_ab^n,  R_ab = R_a + R_b               (3-15, 3-16)
//   R_a = eps_a |P_a| / rho_a^2,  eps_a = K_neg (P_a < 0), K_pos (P_a > 0), 0 (P_a = 0)
//                                                               (3-17, 3-18)
//
// with P the absolute pressure (gauge + backgroundPressure). Checked: each factor acts on its own
// sign branch only, the branch follows the absolute pressure, the exponent n, the normalisation
// by W(dx), and enabled(). Every expectation is worked out by hand from these formulas; the
// comment of each test says which mistake in the model it catches.

#include "kernels/WendlandC2.hpp"
#include "models/eos/TaitEquationOfState.hpp"
#include "models/pressure/MonaghanTensileCorrection.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace sluice;

namespace {

constexpr double Kpos = 0.01, Kneg = 0.2; // the literature values (Gray et al. 2001; Monaghan 2000)

void expectRelNear(double actual, double expected, double rel) {
    EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << "expected " << expected;
}

/// A correction with degree n normalised by W(dx) = 1, for the coefficient tests (which do not
/// depend on the normalisation).
models::MonaghanTensileCorrection withFactors(double kPos, double kNeg) {
    return models::MonaghanTensileCorrection(4.0, kPos, kNeg, 1.0);
}

} // namespace

TEST(TensileCorrection, PositiveFactorActsOnPositivePressureOnly) {
    // P = +2000 Pa, rho = 1000: |P| / rho^2 = 2000 / 1e6 = 2e-3, so R = K_pos * 2e-3.
    //   K_pos = 0.01 -> 2e-5; K_pos = 0.03 -> 6e-5; whatever K_neg is.
    // Swapped branches would give K_neg * 2e-3 = 4e-4 (or 0 with K_neg = 0): caught.
    const double P = 2000.0, rho = 1000.0;
    expectRelNear(withFactors(Kpos, Kneg).coefficient(P, rho), 2e-5, 1e-14);
    expectRelNear(withFactors(Kpos, 0.0).coefficient(P, rho), 2e-5, 1e-14);
    expectRelNear(withFactors(Kpos, 0.7).coefficient(P, rho), 2e-5, 1e-14);
    expectRelNear(withFactors(0.03, Kneg).coefficient(P, rho), 6e-5, 1e-14);
    EXPECT_EQ(withFactors(0.0, Kneg).coefficient(P, rho), 0.0);
    // rho enters squared: rho = 1100, |P| / rho^2 = 2000 / 1210000 = 1.6528925619834711e-3,
    // R = 0.01 * that = 1.6528925619834711e-5.
    expectRelNear(withFactors(Kpos, Kneg).coefficient(P, 1100.0), 1.6528925619834711e-5, 1e-14);
}

TEST(TensileCorrection, NegativeFactorActsOnNegativePressureOnly) {
    // P = -490 Pa (the tension of the validation case), rho = 1000: |P| / rho^2 = 4.9e-4, so
    // R = K_neg * 4.9e-4: K_neg = 0.2 -> 9.8e-5; K_neg = 0.5 -> 2.45e-4; whatever K_pos is.
    // R is positive (|P|, not P): a sign slip would give -9.8e-5. Swapped branches would give
    // K_pos * 4.9e-4 = 4.9e-6: caught.
    const double P = -490.0, rho = 1000.0;
    expectRelNear(withFactors(Kpos, Kneg).coefficient(P, rho), 9.8e-5, 1e-14);
    expectRelNear(withFactors(0.0, Kneg).coefficient(P, rho), 9.8e-5, 1e-14);
    expectRelNear(withFactors(0.7, Kneg).coefficient(P, rho), 9.8e-5, 1e-14);
    expectRelNear(withFactors(Kpos, 0.5).coefficient(P, rho), 2.45e-4, 1e-14);
    EXPECT_EQ(withFactors(Kpos, 0.0).coefficient(P, rho), 0.0);
}

TEST(TensileCorrection, ZeroPressureHasNoCorrection) {
    // eps = 0 at P = 0 (formulation §2.8), whatever the factors.
    EXPECT_EQ(withFactors(Kpos, Kneg).coefficient(0.0, 1000.0), 0.0);
    EXPECT_EQ(withFactors(0.5, 0.5).coefficient(-0.0, 1000.0), 0.0);
}

TEST(TensileCorrection, TheBranchFollowsTheAbsolutePressure) {
    // Tait water, rho0 = 1000, c0 = 20, gamma = 7, with backgroundPressure 1e4 Pa. Expanded to
    // rho = 990 the gauge pressure is B (0.99^7 - 1) = -3881.9801196005714 Pa (see
    // test_TaitEquationOfState.cpp), but the absolute pressure that enters Eq. 3-17 is
    // 10000 - 3881.9801196005714 = 6118.0198803994286 Pa > 0, so eps = K_pos and
    //   R = 0.01 * 6118.0198803994286 / 990^2 = 61.180198803994286 / 980100
    //   = 6.2422404656661857e-5.
    // Had the gauge pressure been used, the K_neg branch would give
    //   0.2 * 3881.9801196005714 / 980100 = 7.9216000808092468e-4,
    // 12.7 times larger, and this test would fail. The model only sees the P it is handed: the
    // check is that absolutePressure() is what selects K_pos, i.e. that a particle in gauge
    // tension but absolute compression gets the positive-pressure factor.
    const eos::TaitEquationOfState eos(1000.0, 20.0, 7.0, 1e4);
    const double rho = 990.0;
    ASSERT_LT(eos.pressure(rho), 0.0);
    ASSERT_GT(eos.absolutePressure(rho), 0.0);
    const auto tensile = withFactors(Kpos, Kneg);
    expectRelNear(tensile.coefficient(eos.absolutePressure(rho), rho), 6.2422404656661857e-5,
                  1e-12);
    // The gauge value would have landed in the other branch, with a different figure.
    expectRelNear(tensile.coefficient(eos.pressure(rho), rho), 7.9216000808092468e-4, 1e-12);
    // A background pressure large enough flips the branch the other way too: at rho = 900 the
    // gauge pressure is -29811.605714285714 Pa, absolute 25000 - 29811.605714285714 =
    // -4811.605714285714 Pa < 0, so K_neg: R = 0.2 * 4811.605714285714 / 810000 =
    // 1.1880507936507936e-3.
    const eos::TaitEquationOfState shifted(1000.0, 20.0, 7.0, 25000.0);
    expectRelNear(tensile.coefficient(shifted.absolutePressure(900.0), 900.0),
                  1.1880507936507936e-3, 1e-12);
}

TEST(TensileCorrection, AtTheInitialSpacingTheTermIsRab) {
    // At r = dx, f = W(dx)/W(dx) = 1 and f^n = 1 for every n: the term is R_a + R_b.
    // Ra = 2e-5, Rb = 9.8e-5 (the two branches above): R_ab = 1.18e-4.
    const double dx = 0.01, Ra = 2e-5, Rb = 9.8e-5;
    const kernels::WendlandC2<2> W(1.3 * dx);
    for (const double n : {1.0, 2.0, 3.0, 4.0, 8.0, 2.5, 10.0}) {
        const models::MonaghanTensileCorrection tensile(n, Kpos, Kneg, W.W(dx));
        expectRelNear(tensile.pairTerm(Ra, Rb, W.W(dx)), 1.18e-4, 1e-14);
    }
}

TEST(TensileCorrection, TheExponentActsOnTheKernelRatio) {
    // Wendland C2 with h = 2 dx, so that q = r/h is 1/2 at dx and 1 at 2 dx; alpha_d cancels in f:
    //   W(dx)   ~ (1 - 1/4)^4 (2/2 + 1) = (81/256) * 2 = 81/128
    //   W(2 dx) ~ (1 - 1/2)^4 (2 + 1)   = 3/16
    //   W(0)    ~ 1
    // so f(2 dx) = (3/16) / (81/128) = 8/27 and f(0) = 128/81.
    // Term(n=4) / term(n=2) = f^2 = 64/729 = 0.087791495198902606; a model that ignored n, used
    // n - 1 or n + 1 factors, or skipped the normalisation gives another ratio.
    const double dx = 0.01, Ra = 2e-5, Rb = 9.8e-5, Rab = 1.18e-4;
    const kernels::WendlandC2<2> W(2.0 * dx);
    const double wdx = W.W(dx);
    const models::MonaghanTensileCorrection n2(2.0, Kpos, Kneg, wdx), n4(4.0, Kpos, Kneg, wdx);
    const double w2dx = W.W(2.0 * dx);
    expectRelNear(n4.pairTerm(Ra, Rb, w2dx) / n2.pairTerm(Ra, Rb, w2dx), 64.0 / 729.0, 1e-13);
    // The terms themselves: R_ab (8/27)^2 and R_ab (8/27)^4 = R_ab 4096/531441.
    expectRelNear(n2.pairTerm(Ra, Rb, w2dx), Rab * 64.0 / 729.0, 1e-13);
    expectRelNear(n4.pairTerm(Ra, Rb, w2dx), Rab * 4096.0 / 531441.0, 1e-13);
    // Closer than dx the term grows: at r = 0, R_ab (128/81)^4 = R_ab 268435456/43046721.
    expectRelNear(n4.pairTerm(Ra, Rb, W.W(0.0)), Rab * 268435456.0 / 43046721.0, 1e-13);
    // Non-integer and large degrees (the std::pow path): (8/27)^2.5 = 0.047787637109624569,
    // (8/27)^10 = 1073741824 / 205891132094649.
    const models::MonaghanTensileCorrection n25(2.5, Kpos, Kneg, wdx), n10(10.0, Kpos, Kneg, wdx);
    expectRelNear(n25.pairTerm(Ra, Rb, w2dx), Rab * 0.047787637109624569, 1e-13);
    expectRelNear(n10.pairTerm(Ra, Rb, w2dx), Rab * 1073741824.0 / 205891132094649.0, 1e-13);
}

TEST(TensileCorrection, TheExponentAtTheDefaultSmoothingLength) {
    // h = 1.3 dx: q(dx) = 1/1.3 = 0.76923076923076923, W(dx) ~ (1 - q/2)^4 (2q + 1)
    // = 0.61538461538461538^4 * 2.5384615384615385 = 0.36404672320781701 (alpha cancels).
    // f(0) = 1/0.36404672320781701 = 2.7469001538825758, f(0)^4 = 56.933973484006962: the
    // 56.9 of the table in formulation §2.6.
    // At r = 1.5 dx, q = 1.5/1.3, W ~ (1 - 0.57692307692307692)^4 * 3.3076923076923077
    // = 0.10597476251908870, f = 0.29110209147135417, f^2 = 0.084740427658996648: the ratio of
    // the n = 4 and n = 2 terms.
    const double dx = 0.01, Ra = 2e-5, Rb = 9.8e-5, Rab = 1.18e-4;
    const kernels::WendlandC2<2> W(1.3 * dx);
    const models::MonaghanTensileCorrection n2(2.0, Kpos, Kneg, W.W(dx));
    const models::MonaghanTensileCorrection n4(4.0, Kpos, Kneg, W.W(dx));
    expectRelNear(n4.pairTerm(Ra, Rb, W.W(0.0)), Rab * 56.933973484006962, 1e-13);
    const double w = W.W(1.5 * dx);
    expectRelNear(n4.pairTerm(Ra, Rb, w) / n2.pairTerm(Ra, Rb, w), 0.084740427658996648, 1e-13);
}

TEST(TensileCorrection, TheNormalisationByWdxRemovesTheKernelScale) {
    // W(dx) itself varies by orders of magnitude with h, dx and dimension, but with the
    // correction built from the kernel's own W(dx) the term at r = dx is R_ab for all of them.
    // A model that multiplied by W(dx) instead of dividing, or ignored it, fails here.
    const double Ra = 2e-5, Rb = 9.8e-5, Rab = 1.18e-4;
    for (const double dx : {1e-3, 0.01, 1.0}) {
        for (const double hOverDx : {1.0, 1.3, 1.5, 2.0}) {
            const kernels::WendlandC2<2> W2(hOverDx * dx);
            const kernels::WendlandC2<3> W3(hOverDx * dx);
            const models::MonaghanTensileCorrection t2(4.0, Kpos, Kneg, W2.W(dx));
            const models::MonaghanTensileCorrection t3(4.0, Kpos, Kneg, W3.W(dx));
            expectRelNear(t2.pairTerm(Ra, Rb, W2.W(dx)), Rab, 1e-14);
            expectRelNear(t3.pairTerm(Ra, Rb, W3.W(dx)), Rab, 1e-14);
        }
    }
    // Scaling the kernel (its alpha_d) scales W(r) and W(dx) alike and leaves the term alone:
    // with W(dx) = 81/128 and W(2 dx) = 3/16 (h = 2 dx, alpha = 1), the term is R_ab (8/27)^4
    // for alpha = 1, 1e3 and 1e-3.
    for (const double alpha : {1.0, 1e3, 1e-3}) {
        const models::MonaghanTensileCorrection t(4.0, Kpos, Kneg, alpha * 81.0 / 128.0);
        expectRelNear(t.pairTerm(Ra, Rb, alpha * 3.0 / 16.0), Rab * 4096.0 / 531441.0, 1e-13);
    }
    // The value passed to the constructor is the divisor: built with 2 W(dx), the term at
    // r = dx is R_ab / 2^4 = R_ab / 16.
    const kernels::WendlandC2<2> W(1.3 * 0.01);
    const models::MonaghanTensileCorrection doubled(4.0, Kpos, Kneg, 2.0 * W.W(0.01));
    expectRelNear(doubled.pairTerm(Ra, Rb, W.W(0.01)), Rab / 16.0, 1e-14);
}

TEST(TensileCorrection, EnabledUnlessBothFactorsAreZero) {
    // Both 0 (the default) switches the correction off; either one alone switches it on (an
    // "and" in place of the "or" fails the middle two).
    EXPECT_FALSE(withFactors(0.0, 0.0).enabled());
    EXPECT_TRUE(withFactors(Kpos, 0.0).enabled());
    EXPECT_TRUE(withFactors(0.0, Kneg).enabled());
    EXPECT_TRUE(withFactors(Kpos, Kneg).enabled());
    // Off, every particle's R is 0, whatever its pressure, so every pair term is 0.
    const auto off = withFactors(0.0, 0.0);
    for (const double P : {-1e5, -490.0, 490.0, 1e5}) {
        EXPECT_EQ(off.coefficient(P, 1000.0), 0.0) << "P = " << P;
    }
    EXPECT_EQ(off.pairTerm(0.0, 0.0, 3.0), 0.0);
}
