// SPDX-License-Identifier: Apache-2.0
// Monaghan's tensile correction (seed Eq. 3-13..3-18) at work: a periodic box of fluid held at
// 99.5 % of its rest density, so under a uniform tension of -490 Pa (c0 = 10 m/s, cubic spline
// at h/dx = 1.3, as in Monaghan 2000), with particles displaced by 1 % of dx at random. Without
// the correction the tensile instability pulls particles onto each other (pairs closer than
// 5 % of dx); with K_neg = 0.2 the repulsion f^4 (23.6 times larger at r = 0 than at dx) keeps
// every pair more than a quarter of dx apart. The figure is the smallest distance between two
// particles over 0.5 s, relative to dx.

#include "ValidationCase.hpp"
#include "io/ParticleFile.hpp"
#include "kernels/CubicSpline.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <sstream>

using namespace sluice;

namespace {

double smallestDistanceOverRun(double negativeFactor) {
    const std::string sphDict = R"(solver: wcsph
dimensions: 2
domain: {min: [0, 0], max: [0.3, 0.3], periodic: [x, y]}
kernel: {type: cubicSpline, smoothingLengthRatio: 1.3}
viscosity: {model: morris}
densityDiffusion: {model: none}
tensileCorrection: {stabilityDegree: 4, stabilityNegativeFactor: )" +
                                std::to_string(negativeFactor) + R"(, stabilityPositiveFactor: 0}
time: {endTime: 0.5, writeInterval: 0.05}
)";
    validation::ValidationCase c(
        "tensile" + std::to_string(negativeFactor),
        {{"system/sphDict", sphDict},
         {"system/particleDict", "dimensions: 2\nparticleSpacing: 0.01\nregions:\n"
                                 "  - {name: water, box: {min: [0, 0], max: [0.3, 0.3]}}\n"},
         {"constant/fluidProperties", "density: 1000\nkinematicViscosity: 1.0e-6\nsoundSpeed: 10\n"
                                      "gravity: [0, 0]\n"}});
    c.generate<2>();
    // Stretch the fluid: density 0.995 rho0 everywhere, positions jittered by 1 % of dx.
    const auto file = c.dir() / "0" / "particles.vtp";
    auto start = io::readParticleFile<2>(file);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> jitter(-1e-4, 1e-4);
    for (std::size_t i = 0; i < start.particles.size(); ++i) {
        start.particles.density[i] = 995.0;
        start.particles.position[i] += Eigen::Vector2d(jitter(rng), jitter(rng));
    }
    io::writeParticleFile<2>(file, start.particles, 0.0, 0.01);

    std::stringstream log;
    wcsph::WcsphSolver<2, kernels::CubicSpline<2>> solver(c.load<2>(), log);
    particles::PeriodicDomain<2> box{
        Eigen::Vector2d::Zero(), Eigen::Vector2d(0.3, 0.3), {true, true}};
    double smallest = 1.0;
    const int rc = validation::run(solver, 0.5, 0.05, log, [&](double, bool) {
        const auto& x = solver.particles().position;
        particles::NeighbourSearch<2> search(0.01, box);
        search.findNeighbours(x);
        for (std::size_t i = 0; i < x.size(); ++i) {
            for (const auto j : search.neighbours(i)) {
                smallest = std::min(smallest, search.separation(x[i], x[j]).norm() / 0.01);
            }
        }
    });
    EXPECT_EQ(rc, 0) << log.str();
    std::printf("tensile test, stabilityNegativeFactor %.1f: smallest pair distance over 0.5 s = "
                "%.3f dx, pressure %.0f Pa\n",
                negativeFactor, smallest, solver.particles().pressure[0]);
    return smallest;
}

} // namespace

TEST(WcsphTensileCorrection, KeepsParticlesApartUnderTension) {
    const double off = smallestDistanceOverRun(0.0);
    const double on = smallestDistanceOverRun(0.2);
    EXPECT_LT(off, 0.05) << "without the correction the particles should pair up";
    EXPECT_GT(on, 0.25) << "with K_neg = 0.2 the particles should keep apart";
}
