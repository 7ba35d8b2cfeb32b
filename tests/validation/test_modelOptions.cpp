// SPDX-License-Identifier: Apache-2.0
// Options that change a model's equation, checked in the solver itself rather than in the model
// alone (a copy of the equation elsewhere could ignore them): on a periodic box of L/dx 20 at
// rest density, WCSPH's first acceleration (the one the constructor computes) is
// - with viscosity.latticeCorrection, Morris's term divided by the lattice's second moment
//   (doc/theory.md §6.2): a_corrected = a / latticeMoment for every particle;
// - with equationOfState.backgroundPressure p_bg, changed by exactly the pressure gradient of a
//   uniform absolute pressure p_bg, -2 p_bg / rho0^2 sum_b m_b grad_a W_ab (Eq. 3-13 with
//   absolute pressure; doc/theory.md §4.1): nothing on the regular lattice, where the gradient
//   sums vanish, and that much on a jittered one.

#include "ValidationCase.hpp"
#include "kernels/LatticeSum.hpp"
#include "kernels/WendlandC2.hpp"
#include "models/viscosity/MorrisViscosity.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <sstream>

using namespace sluice;
using validation::exact;
using Solver = wcsph::WcsphSolver<2, kernels::WendlandC2<2>>;
using Vec2 = Eigen::Vector2d;

namespace {

constexpr int n = 20;
constexpr double L = 1.0, dx = L / n, hOverDx = 1.5, rho0 = 1000.0, nu = 0.01;

/// A periodic box of n x n particles at rest density, a shear u = sin(2 pi y) in x; each
/// position moved by up to `jitter` dx.
std::vector<Vec2> writeBox(const validation::ValidationCase& c, double jitter) {
    particles::ParticleSet<2> set;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> shake(-jitter * dx, jitter * dx);
    std::vector<Vec2> positions;
    std::int64_t id = 0;
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const Vec2 x((i + 0.5) * dx + shake(random), (j + 0.5) * dx + shake(random));
            const Vec2 v(std::sin(2.0 * std::numbers::pi * x.y()), 0.0);
            set.add(x, v, rho0, 0.0, rho0 * dx * dx, particles::Kind::fluid, id++);
            positions.push_back(x);
        }
    }
    io::writeTimeDirectory<2>(c.dir(), 0.0, set, dx);
    return positions;
}

std::string sphDict(const std::string& extra) {
    return "solver: wcsph\ndimensions: 2\ndomain: {min: [0, 0], max: [1, 1], periodic: [x, y]}\n"
           "kernel: {type: wendlandC2, smoothingLengthRatio: " +
           exact(hOverDx) + "}\ntime: {endTime: 1}\n" + extra;
}

const std::string fluid = "density: " + exact(rho0) + "\nkinematicViscosity: " + exact(nu) +
                          "\nsoundSpeed: 10\ngravity: [0, 0]\n";

/// The first acceleration of the solver on the box, by particle id.
std::vector<Vec2> firstAcceleration(const std::string& name, const std::string& extra,
                                    double jitter) {
    validation::ValidationCase c(
        name, {{"system/sphDict", sphDict(extra)}, {"constant/fluidProperties", fluid}});
    writeBox(c, jitter);
    std::stringstream log;
    const Solver solver(c.load<2>(), log);
    std::vector<Vec2> a(solver.particles().size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        a[static_cast<std::size_t>(solver.particles().id[i])] = solver.acceleration()[i];
    }
    return a;
}

double largest(const std::vector<Vec2>& a) {
    double m = 0.0;
    for (const auto& x : a) {
        m = std::max(m, x.norm());
    }
    return m;
}

} // namespace

TEST(ModelOptions, LatticeCorrectionDividesTheFirstAccelerationByTheMoment) {
    const std::string morris = "viscosity: {model: morris, latticeCorrection: ";
    const auto plain = firstAcceleration("latticePlain", morris + "false}\n", 0.0);
    const auto corrected = firstAcceleration("latticeCorrected", morris + "true}\n", 0.0);
    const kernels::WendlandC2<2> W(hOverDx * dx);
    const double moment = models::MorrisViscosity::latticeMoment<2>(W, dx, 0.01 * dx * dx);
    double worst = 0.0;
    for (std::size_t i = 0; i < plain.size(); ++i) {
        worst = std::max(worst, (corrected[i] - plain[i] / moment).norm());
    }
    std::printf("latticeCorrection: moment %.6f, max |a_corrected - a / moment| = %.2e of max "
                "|a| %.3g m/s^2\n",
                moment, worst, largest(plain));
    EXPECT_GT(largest(plain), 0.1); // the shear's viscous acceleration, nu (2 pi)^2 = 0.39 ...
    EXPECT_LT(worst, 1e-12 * largest(plain));
    EXPECT_GT(std::abs(1.0 - moment), 1e-3); // ... and a correction large enough to be seen
}

TEST(ModelOptions, BackgroundPressureActsOnlyWhereTheGradientSumsDoNot) {
    const double pBackground = 2000.0;
    const std::string background =
        "equationOfState: {backgroundPressure: " + exact(pBackground) + "}\n";
    // The regular lattice: sum_b m_b grad W_ab = 0, so p_bg changes nothing but round-off.
    const auto regular0 = firstAcceleration("bgRegular0", "", 0.0);
    const auto regular = firstAcceleration("bgRegular", background, 0.0);
    double regularChange = 0.0;
    for (std::size_t i = 0; i < regular.size(); ++i) {
        regularChange = std::max(regularChange, (regular[i] - regular0[i]).norm());
    }
    // A jittered lattice (0.1 dx): the change is the uniform pressure's gradient term.
    const double jitter = 0.1;
    const auto jittered0 = firstAcceleration("bgJittered0", "", jitter);
    const auto jittered = firstAcceleration("bgJittered", background, jitter);
    validation::ValidationCase c(
        "bgPositions", {{"system/sphDict", sphDict("")}, {"constant/fluidProperties", fluid}});
    const auto x = writeBox(c, jitter);
    const kernels::WendlandC2<2> W(hOverDx * dx);
    const double m = rho0 * dx * dx;
    const double latticeScale = 1.0 / kernels::latticeGradientMoment<2>(W, dx);
    double worst = 0.0, largestChange = 0.0;
    for (std::size_t a = 0; a < x.size(); ++a) {
        Vec2 sum = Vec2::Zero();
        for (std::size_t b = 0; b < x.size(); ++b) {
            Vec2 r = x[a] - x[b];
            for (int k = 0; k < 2; ++k) {
                r[k] -= L * std::round(r[k] / L); // the periodic image nearest
            }
            if (b != a && r.norm() < W.supportRadius()) {
                sum += m * W.F(r.norm()) * r;
            }
        }
        // times the pressure gradient's lattice scale (kernel.latticeCorrection, the default)
        const Vec2 expected = -2.0 * pBackground / (rho0 * rho0) * latticeScale * sum;
        worst = std::max(worst, (jittered[a] - jittered0[a] - expected).norm());
        largestChange = std::max(largestChange, expected.norm());
    }
    std::printf("backgroundPressure %g Pa: regular lattice change %.2e m/s^2; jittered: change "
                "up to %.3g m/s^2, off the uniform pressure's gradient by %.2e\n",
                pBackground, regularChange, largestChange, worst);
    EXPECT_LT(regularChange, 1e-9 * largest(regular0) + 1e-9);
    EXPECT_GT(largestChange, 1.0);
    EXPECT_LT(worst, 1e-9 * largestChange);
}
