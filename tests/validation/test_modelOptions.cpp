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
// And an option that must not change the equations: the Verlet skin of the neighbour lists
// (NeighbourSkin, at the end).

#include "ValidationCase.hpp"
#include "kernels/LatticeSum.hpp"
#include "kernels/WendlandC2.hpp"
#include "models/viscosity/MorrisViscosity.hpp"
#include "solvers/iisph/IisphSolver.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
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

// neighbourSearch.skin (particles/NeighbourSearch.hpp, doc/theory.md §1.4) lists the pairs within
// (1 + skin) support radii and lists again only when a particle has moved half the skin: the
// extra pairs weigh 0 in every sum, so the skin changes only the order of the sums. The dam
// breaks of tutorials/wcsph/damBreak2D and tutorials/iisph/damBreak2D run 0.03 s (violent flow:
// the front at 1.5 m/s) with skin 0 and with skin 0.1 (WCSPH's default; IISPH's is 0): every
// particle ends within 1e-9 m (1e-6 dx) of where it ends without the skin, with fewer listings
// (measured: 57 instead of 998 for WCSPH, 38 instead of 75 for IISPH, whose steps are long).
TEST(NeighbourSkin, ChangesOnlyTheOrderOfTheSums) {
    for (const std::string solverName : {"wcsph", "iisph"}) {
        std::map<std::int64_t, Vec2> reference;
        long listings[2] = {0, 0};
        long steps[2] = {0, 0};
        double largest = 0.0;
        for (const int withSkin : {0, 1}) {
            validation::ValidationCase c(solverName + "/damBreak2D",
                                         "skin_" + solverName + std::to_string(withSkin));
            c.set("system/sphDict", "neighbourSearch.skin", withSkin ? "0.1" : "0");
            c.generate<2>();
            std::stringstream log;
            const auto compare = [&](const auto& solver) {
                const auto& set = solver.particles();
                for (std::size_t i = 0; i < set.size(); ++i) {
                    if (withSkin == 0) {
                        reference[set.id[i]] = set.position[i];
                    } else {
                        largest =
                            std::max(largest, (set.position[i] - reference[set.id[i]]).norm());
                    }
                }
                listings[withSkin] = solver.neighbourListings();
            };
            const auto stepCounter = [&](double, bool) { ++steps[withSkin]; };
            if (solverName == "wcsph") {
                wcsph::WcsphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>("wcsph"), log);
                ASSERT_EQ(validation::run(solver, 0.03, 0.01, log, stepCounter), 0) << log.str();
                compare(solver);
            } else {
                iisph::IisphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>("iisph"), log);
                ASSERT_EQ(validation::run(solver, 0.03, 0.01, log, stepCounter), 0) << log.str();
                compare(solver);
            }
        }
        std::printf("%s damBreak2D to t = 0.03 s: %ld listings in %ld steps without the skin, %ld "
                    "with skin 0.1; largest position difference %.3g m\n",
                    solverName.c_str(), listings[0], steps[0], listings[1], largest);
        EXPECT_EQ(steps[0], steps[1]) << solverName;
        EXPECT_LT(largest, 1e-9) << solverName;
        EXPECT_GE(listings[0], steps[0]) << solverName;    // every step lists without it
        EXPECT_LT(listings[1], listings[0]) << solverName; // fewer with it
    }
}
