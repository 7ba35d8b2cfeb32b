// SPDX-License-Identifier: Apache-2.0
// Monaghan's (1994) evolving elliptical drop: a circle of liquid (R = 1 m, rho0 = 1000 kg/m^3)
// with no gravity and a free surface, started with u = -A0 x, v = A0 y (A0 = 100 1/s) and the
// pressure that keeps it incompressible, p = rho0 A0^2 (R^2 - x^2 - y^2) / 2. It stays an
// ellipse with semi-axes a(t) (along x) and b = R^2 / a, where
//
//   dA/dt = A^2 (a^4 - R^4) / (a^4 + R^4),   da/dt = -A a
//
// (refdata/analytic.py, elliptical_drop, integrated here the same way: RK4). WCSPH with c0 =
// 1400 m/s (Monaghan's), Wendland C2 at h/dx 1.3, no viscosity, Molteni-Colagrossi density
// diffusion and Sun et al.'s shifting (which leaves the free surface alone), at R/dx = 20 and 40
// (1 264 and 5 024 particles; R/dx 80, 20 108 particles, gave +0.47 % and +0.15 % in 75 s: the
// tutorial's finer setting). The semi-axes are measured from the second moments of
// the particles, a = 2 sqrt(<x^2>) and b = 2 sqrt(<y^2>) (exact for a uniform ellipse), and
// must be within 2 % of the exact ones at t = 0.0076 s (Monaghan's time, a = 0.54 R) at every
// resolution. The curves go to <build>/validation/ellipticalDrop.

#include "ValidationCase.hpp"
#include "ValidationResults.hpp"
#include "kernels/WendlandC2.hpp"
#include "models/eos/TaitEquationOfState.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

using namespace sluice;
using validation::exact;

namespace {

constexpr double R = 1.0, A0 = 100.0, rho0 = 1000.0, c0 = 1400.0, endTime = 0.0076;

/// The exact semi-axis a(t) of the drop (RK4 on (A, a), steps of 1e-7 s as analytic.py).
double exactSemiAxis(double t) {
    const auto rhs = [](const std::array<double, 2>& s) {
        const double a4 = std::pow(s[1] / R, 4);
        return std::array<double, 2>{s[0] * s[0] * (a4 - 1.0) / (a4 + 1.0), -s[0] * s[1]};
    };
    const int n = std::max(1, static_cast<int>(std::ceil(t / 1e-7)));
    const double dt = t / n;
    std::array<double, 2> s{A0, R};
    for (int i = 0; i < n; ++i) {
        const auto add = [&](const std::array<double, 2>& k, double f) {
            return std::array<double, 2>{s[0] + f * k[0], s[1] + f * k[1]};
        };
        const auto k1 = rhs(s), k2 = rhs(add(k1, 0.5 * dt)), k3 = rhs(add(k2, 0.5 * dt)),
                   k4 = rhs(add(k3, dt));
        for (int j = 0; j < 2; ++j) {
            s[j] += dt / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
        }
    }
    return s[1];
}

struct Axes {
    double a, b;
};

Axes measuredAxes(const particles::ParticleSet<2>& s) {
    double xx = 0, yy = 0, m = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        xx += s.mass[i] * s.position[i].x() * s.position[i].x();
        yy += s.mass[i] * s.position[i].y() * s.position[i].y();
        m += s.mass[i];
    }
    return {2.0 * std::sqrt(xx / m), 2.0 * std::sqrt(yy / m)};
}

/// The largest of |a / a_exact - 1|, |b / b_exact - 1| at endTime.
double axesError(int n) {
    const double dx = R / n;
    validation::ValidationCase c(
        "ellipticalDrop" + std::to_string(n),
        {{"system/sphDict", "solver: wcsph\ndimensions: 2\ndomain: {min: [-3, -3], max: [3, "
                            "3]}\nkernel: {type: wendlandC2, smoothingLengthRatio: "
                            "1.3}\nviscosity: {model: none}\ndensityDiffusion: {model: "
                            "molteniColagrossi}\nparticleShifting: {model: sun}\ntime: {endTime: " +
                                exact(endTime) + ", writeInterval: 1}\n"},
         {"constant/fluidProperties", "density: " + exact(rho0) +
                                          "\nkinematicViscosity: 0\nsoundSpeed: " + exact(c0) +
                                          "\ngravity: [0, 0]\n"}});
    const eos::TaitEquationOfState tait(rho0, c0, 7.0);
    particles::ParticleSet<2> set;
    std::int64_t id = 0;
    for (int j = -n; j < n; ++j) {
        for (int i = -n; i < n; ++i) {
            const Eigen::Vector2d x((i + 0.5) * dx, (j + 0.5) * dx);
            if (x.norm() >= R) {
                continue;
            }
            const double p = 0.5 * rho0 * A0 * A0 * (R * R - x.squaredNorm());
            const double rho = tait.density(p);
            set.add(x, Eigen::Vector2d(-A0 * x.x(), A0 * x.y()), rho, p, rho * dx * dx,
                    particles::Kind::fluid, id++);
        }
    }
    io::writeTimeDirectory<2>(c.dir(), 0.0, set, dx);
    std::stringstream log;
    wcsph::WcsphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>(), log);
    std::vector<std::vector<double>> curve;
    const auto measure = [&](double t) {
        const auto axes = measuredAxes(solver.particles());
        const double a = exactSemiAxis(t);
        curve.push_back({t, axes.a, a, axes.b, R * R / a});
    };
    measure(0.0);
    const Axes start = measuredAxes(solver.particles());
    EXPECT_EQ(validation::run(solver, endTime, endTime / 38, log,
                              [&](double t, bool sample) {
                                  if (sample) {
                                      measure(t);
                                  }
                              }),
              0)
        << log.str();
    const Axes end = measuredAxes(solver.particles());
    const double a = exactSemiAxis(endTime), b = R * R / a;
    const double ea = end.a / a - 1.0, eb = end.b / b - 1.0;
    std::printf("ellipticalDrop R/dx = %d (%zu particles): at t = 0 a = %.4f, b = %.4f; at t = "
                "%g s a = %.4f (exact %.4f, %+.2f %%), b = %.4f (exact %.4f, %+.2f %%)\n",
                n, set.size(), start.a, start.b, endTime, end.a, a, 100 * ea, end.b, b, 100 * eb);
    const std::string name = "wcsph.R/dx=" + std::to_string(n);
    validation::recordTable("ellipticalDrop", "wcsph_" + std::to_string(n),
                            {"t", "a", "aExact", "b", "bExact"}, curve);
    validation::recordFigure("ellipticalDrop", name + ".aError", ea);
    validation::recordFigure("ellipticalDrop", name + ".bError", eb);
    return std::max(std::abs(ea), std::abs(eb));
}

} // namespace

TEST(EllipticalDrop, SemiAxesFollowMonaghansSolution) {
    for (const int n : {20, 40}) {
        EXPECT_LT(axesError(n), 0.02) << "R/dx = " << n;
    }
}
