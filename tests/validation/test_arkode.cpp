// SPDX-License-Identifier: Apache-2.0
// integrator.type: arkode (integration/ArkodeIntegrator.hpp) on a smooth flow: a Taylor-Green
// vortex, 2D periodic, Re = 100 (U = 1 m/s, L = 1 m, nu = 0.01 m^2/s, c0 = 10 U), 32 x 32
// particles, over t = 0.02 s. Each ERK table runs with fixed steps dt, dt/2, dt/4 (dt = 1e-3 s,
// the stable step); the error of the final positions and velocities against a run of the same
// table at dt/32 falls with the table's order, within 0.3. The adaptive mode (Bogacki-Shampine)
// with relativeTolerance 1e-6, 1e-7, 1e-8 (below which the error control, not the stable step,
// sets the steps) ends within its tolerance of a Dormand-Prince run at dt/32, and the error
// falls with the tolerance. The error is the spatial discretisation's own ODE solution,
// not the Navier-Stokes one: this checks the time integration only.

#include "ValidationCase.hpp"
#include "kernels/WendlandC2.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <sstream>

using namespace sluice;
using validation::exact;

namespace {

constexpr int n = 32;
constexpr double endTime = 0.02, U = 1.0;

struct State {
    std::map<std::int64_t, Eigen::Vector2d> x, v;
    long steps = 0;
    long rejected = 0;
    long arkodeSteps = 0;
};

/// Runs the vortex with an integrator block (YAML) and returns the final state.
State runVortex(const std::string& name, const std::string& integrator, const std::string& time) {
    validation::ValidationCase c(
        "taylorGreenArkode_" + name,
        {{"system/sphDict", "solver: wcsph\ndimensions: 2\ndomain: {min: [0, 0], max: [1, 1], "
                            "periodic: [x, y]}\nkernel: {type: wendlandC2, "
                            "smoothingLengthRatio: 1.3}\nviscosity: {model: morris}\n"
                            "densityDiffusion: {model: molteniColagrossi}\nintegrator: " +
                                integrator + "\ntime: {endTime: " + exact(endTime) +
                                ", writeInterval: " + exact(endTime) + ", " + time + "}\n"},
         {"constant/fluidProperties",
          "density: 1\nkinematicViscosity: 0.01\nsoundSpeed: 10\ngravity: [0, 0]\n"}});
    particles::ParticleSet<2> set;
    const double dx = 1.0 / n, pi = std::numbers::pi;
    std::int64_t id = 0;
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector2d x((i + 0.5) * dx, (j + 0.5) * dx);
            const Eigen::Vector2d v(-U * std::cos(2 * pi * x.x()) * std::sin(2 * pi * x.y()),
                                    U * std::sin(2 * pi * x.x()) * std::cos(2 * pi * x.y()));
            set.add(x, v, 1.0, 0.0, dx * dx, particles::Kind::fluid, id++);
        }
    }
    io::writeTimeDirectory<2>(c.dir(), 0.0, set, dx);
    std::stringstream log;
    wcsph::WcsphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>(), log);
    State s;
    const int rc = validation::run(solver, endTime, endTime, log, [&](double, bool) {
        ++s.steps;
        const std::string extra = solver.report().extra;
        const auto at = extra.find("rejectedSteps = ");
        if (at != std::string::npos) {
            s.rejected += std::stol(extra.substr(at + 16));
            s.arkodeSteps += std::stol(extra.substr(extra.find("arkodeSteps = ") + 14));
        }
    });
    EXPECT_EQ(rc, 0) << log.str();
    if (std::getenv("SLUICE_TEST_LOG")) {
        std::printf("%s", log.str().c_str());
    }
    const auto& p = solver.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        s.x[p.id[i]] = p.position[i];
        s.v[p.id[i]] = p.velocity[i];
    }
    return s;
}

/// max over particles of |x - x_ref| / dx + |v - v_ref| / U (positions across the period).
double difference(const State& a, const State& b) {
    double worst = 0.0;
    for (const auto& [id, x] : a.x) {
        Eigen::Vector2d d = x - b.x.at(id);
        for (int k = 0; k < 2; ++k) {
            d[k] -= std::nearbyint(d[k]); // period 1
        }
        worst = std::max(worst, d.norm() * n + (a.v.at(id) - b.v.at(id)).norm() / U);
    }
    return worst;
}

std::string fixedStep(const std::string& method) {
    return "{type: arkode, arkode: {method: " + method + "}}";
}

void checkOrder(const std::string& method, int order) {
    const double dt = 1.0e-3;
    const State reference =
        runVortex(method + "_ref", fixedStep(method), "fixedDeltaT: " + exact(dt / 32));
    std::vector<double> errors;
    for (const int k : {1, 2, 4}) {
        errors.push_back(difference(runVortex(method + std::to_string(k), fixedStep(method),
                                              "fixedDeltaT: " + exact(dt / k)),
                                    reference));
    }
    const double p1 = std::log2(errors[0] / errors[1]), p2 = std::log2(errors[1] / errors[2]);
    std::printf("taylorGreen %s (order %d): error at dt, dt/2, dt/4 = %.3e, %.3e, %.3e; observed "
                "order %.2f, %.2f\n",
                method.c_str(), order, errors[0], errors[1], errors[2], p1, p2);
    EXPECT_NEAR(p1, order, 0.3) << method;
    EXPECT_NEAR(p2, order, 0.3) << method;
}

} // namespace

TEST(Arkode, HeunEulerIsSecondOrder) {
    checkOrder("ARKODE_HEUN_EULER_2_1_2", 2);
}

TEST(Arkode, BogackiShampineIsThirdOrder) {
    checkOrder("ARKODE_BOGACKI_SHAMPINE_4_2_3", 3);
}

TEST(Arkode, ZonneveldIsFourthOrder) {
    checkOrder("ARKODE_ZONNEVELD_5_3_4", 4);
}

TEST(Arkode, AdaptiveStepsMeetTheirTolerance) {
    const std::string method = "ARKODE_BOGACKI_SHAMPINE_4_2_3";
    const State reference = runVortex("adaptive_ref", fixedStep("ARKODE_DORMAND_PRINCE_7_4_5"),
                                      "fixedDeltaT: 3.125e-5");
    std::vector<double> errors;
    for (const double tolerance : {1.0e-6, 1.0e-7, 1.0e-8}) {
        const State s = runVortex("adaptive" + exact(tolerance),
                                  "{type: arkode, arkode: {method: " + method +
                                      ", adaptive: true, relativeTolerance: " + exact(tolerance) +
                                      ", absoluteTolerance: 1.0e-10}}",
                                  "maxDeltaT: 1");
        // The positions are ~0.5 m, so relativeTolerance bounds a local position error of about
        // tolerance * 0.5 m = tolerance * 16 dx; the measure is in dx and U.
        errors.push_back(difference(s, reference));
        std::printf("taylorGreen %s adaptive, relativeTolerance %.0e: %ld steps in %ld ARKODE "
                    "steps (%ld rejected), "
                    "error %.3e (in dx and U), error / (tolerance * n / 2) = %.2f\n",
                    method.c_str(), tolerance, s.steps, s.arkodeSteps, s.rejected, errors.back(),
                    errors.back() / (tolerance * n / 2));
        // Within the tolerance: the error of the positions (about 0.5 m = n/2 dx large) below
        // relativeTolerance of their size.
        EXPECT_LT(errors.back(), tolerance * n / 2);
    }
    // The error follows the tolerance: the local error control of a third-order table with a
    // second-order embedding makes the global error about proportional to it (slope 1).
    for (std::size_t k = 1; k < errors.size(); ++k) {
        const double slope = std::log10(errors[k - 1] / errors[k]);
        std::printf("taylorGreen adaptive: error falls by 10^%.2f per decade of tolerance\n",
                    slope);
        EXPECT_GT(slope, 0.5);
    }
}
