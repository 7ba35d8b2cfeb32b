// SPDX-License-Identifier: Apache-2.0
// eos::TaitEquationOfState, seed Eq. 3-12 (formulation §2.3, doc/theory.md §4):
//
//   p = p_bg + B [ (rho / rho0)^gamma - 1 ],   B = rho0 c0^2 / gamma,
//
// pressure() returning the gauge pressure p - p_bg and absolutePressure() p itself. Checked
// against values worked out by hand below, the speed of sound the law implies
// (c^2 = dp/drho = c0^2 (rho/rho0)^(gamma-1), by central differences), density() as the inverse
// of pressure(), and the linear law gamma = 1.

#include "models/eos/TaitEquationOfState.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace sluice;

namespace {

// The water-like case used throughout: rho0 = 1000 kg/m^3, c0 = 20 m/s, gamma = 7, so
// B = 1000 * 20^2 / 7 = 400000 / 7 = 57142.857142857142857... Pa.
constexpr double rho0 = 1000.0, c0 = 20.0, gamma7 = 7.0;
constexpr double B = 57142.857142857142857;

// Relative tolerance for values written out by hand to 15+ significant digits.
constexpr double handTol = 1e-13;

void expectRelNear(double actual, double expected, double rel) {
    EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << "expected " << expected;
}

/// sqrt(dp/drho) by a central difference of step d [kg/m^3] on the gauge pressure.
double soundSpeedByDifferences(const eos::TaitEquationOfState& eos, double rho, double d) {
    return std::sqrt((eos.pressure(rho + d) - eos.pressure(rho - d)) / (2.0 * d));
}

} // namespace

TEST(TaitEquationOfState, PressureMatchesHandValues) {
    const eos::TaitEquationOfState eos(rho0, c0, gamma7, 0.0);
    // 1.01^7 = 1.0721353521070100 (exact: 1.07213535210701), so
    // p(1010) = B * 0.07213535210701 = 4122.0201204005714... Pa.
    expectRelNear(eos.pressure(1010.0), 4122.0201204005714, handTol);
    // 0.99^7 = 0.93206534790699 (exact), so p(990) = B * (-0.06793465209301) = -3881.9801196005714
    // Pa.
    expectRelNear(eos.pressure(990.0), -3881.9801196005714, handTol);
    // 1.1^7 = 1.9487171, p(1100) = B * 0.9487171 = 54212.405714285714 Pa.
    expectRelNear(eos.pressure(1100.0), 54212.405714285714, handTol);
    // 0.9^7 = 0.4782969, p(900) = B * (-0.5217031) = -29811.605714285714 Pa.
    expectRelNear(eos.pressure(900.0), -29811.605714285714, handTol);
    // At rest density the bracket is exactly 0.
    EXPECT_EQ(eos.pressure(rho0), 0.0);
    // The stiffening: a 1 % compression costs more than a 1 % expansion relieves.
    EXPECT_GT(eos.pressure(1010.0), -eos.pressure(990.0));
}

TEST(TaitEquationOfState, BackgroundPressureOnlyShiftsTheAbsolutePressure) {
    const double pBg = 25000.0;
    const eos::TaitEquationOfState plain(rho0, c0, gamma7, 0.0);
    const eos::TaitEquationOfState shifted(rho0, c0, gamma7, pBg);
    EXPECT_EQ(shifted.backgroundPressure(), pBg);
    EXPECT_EQ(plain.backgroundPressure(), 0.0);
    for (const double rho : {900.0, 990.0, 1000.0, 1010.0, 1100.0}) {
        // The gauge pressure does not see p_bg at all (same arithmetic, so bit for bit) ...
        EXPECT_EQ(shifted.pressure(rho), plain.pressure(rho)) << "rho = " << rho;
        // ... and without p_bg the absolute pressure is the gauge pressure.
        EXPECT_EQ(plain.absolutePressure(rho), plain.pressure(rho)) << "rho = " << rho;
        // density() inverts the gauge pressure, with or without p_bg.
        expectRelNear(shifted.density(shifted.pressure(rho)), rho, 1e-14);
    }
    // Absolute pressure = p_bg + gauge, against the hand values of PressureMatchesHandValues:
    // 25000 + 4122.0201204005714 = 29122.020120400571, 25000 - 3881.9801196005714 =
    // 21118.019880399429, and 25000 at rest.
    expectRelNear(shifted.absolutePressure(1010.0), 29122.020120400571, handTol);
    expectRelNear(shifted.absolutePressure(990.0), 21118.019880399429, handTol);
    EXPECT_EQ(shifted.absolutePressure(rho0), pBg);
    // Expanded by 10 %, the gauge pressure is negative (-29811.6 Pa) but the absolute pressure,
    // 25000 - 29811.605714285714 = -4811.605714285714 Pa, is still the sum.
    expectRelNear(shifted.absolutePressure(900.0), -4811.605714285714, 1e-12);
}

TEST(TaitEquationOfState, SoundSpeedAtRestDensityIsC0) {
    const eos::TaitEquationOfState eos(rho0, c0, gamma7, 0.0);
    // Step 1e-4 rho0: truncation error (gamma-1)(gamma-2)/6 (d/rho0)^2 = 5e-8 in c^2, round-off
    // ~ B eps / d ~ 1e-10; both far below the 1e-6 asked of c.
    const double c = soundSpeedByDifferences(eos, rho0, 1e-4 * rho0);
    EXPECT_LT(std::abs(c - c0) / c0, 1e-6) << "c = " << c;
    // The background pressure is a constant and leaves c alone.
    const eos::TaitEquationOfState shifted(rho0, c0, gamma7, 1e5);
    EXPECT_LT(std::abs(soundSpeedByDifferences(shifted, rho0, 0.1) - c0) / c0, 1e-6);
    EXPECT_EQ(eos.soundSpeed(), c0);
}

TEST(TaitEquationOfState, SoundSpeedAwayFromRestFollowsTheLocalLaw) {
    // c(rho) = c0 (rho/rho0)^((gamma-1)/2) = c0 (rho/rho0)^3 for gamma = 7:
    //   rho = 1030: 20 * 1.03^3 = 20 * 1.092727 = 21.85454 m/s
    //   rho =  970: 20 * 0.97^3 = 20 * 0.912673 = 18.25346 m/s
    //   rho = 1100: 20 * 1.1^3  = 20 * 1.331    = 26.62    m/s
    const eos::TaitEquationOfState eos(rho0, c0, gamma7, 0.0);
    const double d = 0.1;
    expectRelNear(soundSpeedByDifferences(eos, 1030.0, d), 21.85454, 1e-6);
    expectRelNear(soundSpeedByDifferences(eos, 970.0, d), 18.25346, 1e-6);
    expectRelNear(soundSpeedByDifferences(eos, 1100.0, d), 26.62, 1e-6);
    // And for a non-integer exponent, gamma = 1.4 (an ideal gas-like law), against the formula.
    const eos::TaitEquationOfState soft(1.2, 340.0, 1.4, 0.0);
    for (const double rho : {0.9, 1.2, 1.5}) {
        expectRelNear(soundSpeedByDifferences(soft, rho, 1e-5),
                      340.0 * std::pow(rho / 1.2, 0.5 * (1.4 - 1.0)), 1e-6);
    }
}

TEST(TaitEquationOfState, DensityInvertsPressure) {
    const eos::TaitEquationOfState eos(rho0, c0, gamma7, 3000.0);
    // Pressure -> density -> pressure, from deep tension (-0.9 B, where 1 + p/B = 0.1) to
    // strong compression (10 B). |p| >= 0.01 B: closer to 0 the subtraction in pressure() loses
    // digits (absolute error ~ B eps), so a relative bound means nothing there.
    for (const double pOverB : {-0.9, -0.5, -0.1, -0.01, 0.01, 0.1, 1.0, 10.0}) {
        const double p = pOverB * B;
        expectRelNear(eos.pressure(eos.density(p)), p, 1e-12);
    }
    // Density -> pressure -> density, including small departures from rho0.
    for (const double rho : {720.0, 900.0, 999.0, 999.999, 1000.001, 1001.0, 1100.0, 1400.0}) {
        expectRelNear(eos.density(eos.pressure(rho)), rho, 1e-12);
    }
    EXPECT_DOUBLE_EQ(eos.density(0.0), rho0);
    // The hand values of PressureMatchesHandValues, backwards.
    expectRelNear(eos.density(4122.0201204005714), 1010.0, 1e-12);
    expectRelNear(eos.density(-3881.9801196005714), 990.0, 1e-12);
}

TEST(TaitEquationOfState, GammaOneIsTheLinearLaw) {
    // gamma = 1: B = rho0 c0^2 and p = B (rho/rho0 - 1) = c0^2 (rho - rho0).
    const eos::TaitEquationOfState eos(rho0, c0, 1.0, 0.0);
    EXPECT_EQ(eos.pressureDegree(), 1.0);
    // 400 * 10 = 4000 Pa, 400 * (-10) = -4000 Pa, 400 * 250 = 100000 Pa, 400 * (-300) = -120000.
    expectRelNear(eos.pressure(1010.0), 4000.0, 1e-12);
    expectRelNear(eos.pressure(990.0), -4000.0, 1e-12);
    expectRelNear(eos.pressure(1250.0), 100000.0, 1e-12);
    expectRelNear(eos.pressure(700.0), -120000.0, 1e-12);
    // Its inverse is rho = rho0 + p / c0^2, and its sound speed is c0 at every density.
    expectRelNear(eos.density(4000.0), 1010.0, 1e-14);
    expectRelNear(eos.density(-120000.0), 700.0, 1e-14);
    for (const double rho : {700.0, 1000.0, 1250.0}) {
        EXPECT_LT(std::abs(soundSpeedByDifferences(eos, rho, 0.1) - c0) / c0, 1e-9);
    }
}
