// SPDX-License-Identifier: Apache-2.0
// A wall with a motion law (models/boundary/WallMotion.hpp) against an exact solution: Stokes'
// second problem in a channel. The lower plate oscillates along x, x(t) = A sin(omega t)
// (motion: sinusoid; U = A omega = 2.5e-4 m/s, f = 1 Hz), the upper plate, L = 3 mm away
// (5.3 Stokes-layer thicknesses delta = sqrt(2 nu / omega)), is fixed; nu = 1e-6 m^2/s. The
// periodic solution is
//
//   u(y, t) = Re[ U e^{i omega t} sinh(kappa (L - y)) / sinh(kappa L) ],  kappa = (1 + i) / delta.
//
// The fluid starts on it (velocities set from the formula at t = 0) and runs one period; the
// profile must stay within 2 % of U at each quarter period, for WCSPH (h/dx 2) and IISPH
// (h/dx 1.5), L/dx = 60. A plate that followed its velocity with a lag or drifted would leave
// the orbit.

#include "ValidationCase.hpp"
#include "kernels/WendlandC2.hpp"
#include "solvers/iisph/IisphSolver.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <sstream>

using namespace sluice;
using validation::exact;

namespace {

constexpr double U = 2.5e-4, nu = 1.0e-6, L = 3.0e-3, frequency = 1.0;
const double omega = 2.0 * std::numbers::pi * frequency;

double stokes(double y, double t) {
    const double delta = std::sqrt(2.0 * nu / omega);
    const std::complex<double> kappa(1.0 / delta, 1.0 / delta);
    const std::complex<double> i(0.0, 1.0);
    return std::real(U * std::exp(i * omega * t) * std::sinh(kappa * (L - y)) /
                     std::sinh(kappa * L));
}

template <class Solver>
void checkStokes(const std::string& solverName, double hOverDx) {
    validation::ValidationCase c("wcsph/couette2D", "stokesPlate_" + solverName);
    const double dx = L / 60, length = 16 * dx, wall = 4 * dx;
    c.set("system/sphDict", "solver", solverName);
    c.set("system/sphDict", "kernel.smoothingLengthRatio", exact(hOverDx));
    c.set("system/sphDict", "domain",
          "{min: [0, " + exact(-wall) + "], max: [" + exact(length) + ", " + exact(L + wall) +
              "], periodic: [x]}");
    c.set("system/sphDict", "functions", "{}");
    c.set("system/particleDict", "particleSpacing", exact(dx));
    c.set("system/particleDict", "regions",
          "[{name: water, kind: fluid, box: {min: [0, 0], max: [" + exact(length) + ", " +
              exact(L) + "]}}, {name: plate, kind: movingWall, box: {min: [0, " + exact(-wall) +
              "], max: [" + exact(length) + ", 0]}, motion: {type: sinusoid, amplitude: [" +
              exact(U / omega) + ", 0], frequency: " + exact(frequency) +
              "}}, {name: lid, kind: wall, box: {min: [0, " + exact(L) + "], max: [" +
              exact(length) + ", " + exact(L + wall) + "]}}]");
    c.generate<2>();
    // Start on the periodic solution.
    const auto file = c.dir() / "0" / "particles.vtp";
    auto start = io::readParticleFile<2>(file);
    for (std::size_t i = 0; i < start.particles.size(); ++i) {
        if (start.particles.kindOf(i) == particles::Kind::fluid) {
            start.particles.velocity[i].x() = stokes(start.particles.position[i].y(), 0.0);
        }
    }
    io::writeTimeDirectory<2>(c.dir(), 0.0, start.particles, dx, start.extras);
    std::stringstream log;
    Solver solver(c.load<2>(solverName), log);
    double worst = 0, plateError = 0;
    std::vector<double> quarters;
    const int rc =
        validation::run(solver, 1.0 / frequency, 0.25 / frequency, log, [&](double t, bool sample) {
            const auto& set = solver.particles();
            for (std::size_t i = 0; i < set.size(); ++i) {
                if (set.kindOf(i) == particles::Kind::movingWall) {
                    plateError = std::max(
                        plateError, std::abs(set.velocity[i].x() - U * std::cos(omega * t)) / U);
                }
            }
            if (!sample) {
                return;
            }
            double e = 0;
            for (std::size_t i = 0; i < set.size(); ++i) {
                if (set.kindOf(i) == particles::Kind::fluid) {
                    e = std::max(e, std::abs(set.velocity[i].x() - stokes(set.position[i].y(), t)) /
                                        U);
                }
            }
            quarters.push_back(e);
            worst = std::max(worst, e);
        });
    EXPECT_EQ(rc, 0) << log.str();
    std::printf("stokesPlate %s, L/dx = 60, h/dx = %.1f: max error / U at t = T/4, T/2, 3T/4, T:",
                solverName.c_str(), hOverDx);
    for (const double e : quarters) {
        std::printf(" %.2f %%", 100 * e);
    }
    std::printf("; plate velocity error %.1e\n", plateError);
    EXPECT_EQ(quarters.size(), 4u);
    EXPECT_LT(worst, 0.02);
    EXPECT_LT(plateError, 1e-9);
}

} // namespace

TEST(StokesPlate, WcsphOscillatingPlateStaysOnTheExactSolution) {
    checkStokes<wcsph::WcsphSolver<2, kernels::WendlandC2<2>>>("wcsph", 2.0);
}

TEST(StokesPlate, IisphOscillatingPlateStaysOnTheExactSolution) {
    checkStokes<iisph::IisphSolver<2, kernels::WendlandC2<2>>>("iisph", 1.5);
}
