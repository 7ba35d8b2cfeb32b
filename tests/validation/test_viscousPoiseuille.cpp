// SPDX-License-Identifier: Apache-2.0
// tutorials/wcsph/viscousPoiseuille2D as a test: plane Poiseuille flow of a glycerol-like
// liquid (nu = 1e-3 m^2/s, plates 1 mm apart, body force 0.2 m/s^2, u_max = 2.5e-5 m/s), where
// the explicit-viscous step 0.125 h^2 / nu is 100 to 600 times below the step the solver
// otherwise takes. For WCSPH and IISPH, Morris and Cleary viscosity, run to t = 2 ms (the
// slowest mode exp(-pi^2 nu t / L^2) is 3e-9 of its start) twice: with solution: implicit
// (Eq. 3-22) at the acoustic step (WCSPH) or at maxDeltaT = 1e-4 s (IISPH, whose velocity CFL
// h / u_max is 0.9 s here), and with solution: explicit at the viscous limit. Both must be
// within 2 % of u_max of the steady profile u = F y (L - y) / (2 nu), agree with each other
// within 0.2 % of u_max particle by particle, and the implicit run must take at least 50 times
// fewer steps. The wall times are printed (tests do not time the machine).

#include "ValidationCase.hpp"
#include "kernels/WendlandC2.hpp"
#include "solvers/iisph/IisphSolver.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

using namespace sluice;
using validation::exact;

namespace {

constexpr double F = 0.2, nu = 1.0e-3, L = 1.0e-3, endTime = 0.002;
constexpr double uMax = F * L * L / (8.0 * nu);

struct Run {
    double error = 0; ///< max |u - u_steady| / u_max at endTime
    long steps = 0;
    double seconds = 0;               ///< wall time of the time loop
    double iterations = 0;            ///< mean viscous iterations a step (implicit)
    std::map<std::int64_t, double> u; ///< u of every fluid particle by id
};

template <class Solver>
Run run(const std::string& solverName, const std::string& model, int n, double hOverDx,
        const std::string& solution) {
    validation::ValidationCase c("wcsph/viscousPoiseuille2D",
                                 "viscousPoiseuille_" + solverName + model + solution);
    const double dx = L / n, length = 8.0e-4; // periodic along x: 16 dx at L/dx = 20
    const int layers = hOverDx > 1.5 ? 4 : 3;
    c.set("system/sphDict", "solver", solverName);
    c.set("system/particleDict", "particleSpacing", exact(dx));
    c.set("system/particleDict", "regions",
          "[{name: liquid, kind: fluid, box: {min: [0, 0], max: [" + exact(length) +
              ", 0.001]}}, {name: plates, kind: wall, boxWalls: {min: [0, 0], max: [" +
              exact(length) + ", 0.001], layers: " + std::to_string(layers) +
              ", open: [xmin, xmax]}}]");
    c.set("system/sphDict", "domain.max", "[" + exact(length) + ", 1.1e-3]");
    c.set("system/sphDict", "kernel.smoothingLengthRatio", exact(hOverDx));
    c.set("system/sphDict", "viscosity.model", model);
    c.set("system/sphDict", "viscosity.solution", solution);
    if (solverName == "iisph") {
        c.set("system/sphDict", "time.maxDeltaT", "1.0e-4");
    }
    c.generate<2>();
    std::stringstream log;
    Solver solver(c.load<2>(solverName), log);
    Run r;
    const auto start = std::chrono::steady_clock::now();
    const int rc = validation::run(solver, endTime, endTime, log, [&](double, bool) {
        ++r.steps;
        if (solution == "implicit") {
            const std::string extra = solver.report().extra;
            const auto at = extra.find("viscousIterations = ");
            r.iterations += std::stod(extra.substr(at + 20));
        }
    });
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.iterations /= static_cast<double>(r.steps);
    EXPECT_EQ(rc, 0) << log.str();
    const auto& set = solver.particles();
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (set.kindOf(i) == particles::Kind::fluid) {
            const double y = set.position[i].y();
            const double exactU = F / (2.0 * nu) * y * (L - y);
            r.error = std::max(r.error, std::abs(set.velocity[i].x() - exactU) / uMax);
            r.u[set.id[i]] = set.velocity[i].x();
        }
    }
    return r;
}

template <class Solver>
void compare(const std::string& solverName, const std::string& model, int n, double hOverDx) {
    const Run implicitRun = run<Solver>(solverName, model, n, hOverDx, "implicit");
    const Run explicitRun = run<Solver>(solverName, model, n, hOverDx, "explicit");
    double difference = 0;
    for (const auto& [id, u] : implicitRun.u) {
        difference = std::max(difference, std::abs(u - explicitRun.u.at(id)) / uMax);
    }
    std::printf("viscousPoiseuille2D %s %s, L/dx = %d, h/dx = %.1f: steady max error / u_max "
                "implicit %.2f %% (%ld steps, %.1f viscous iterations a step, %.2f s), explicit "
                "%.2f %% (%ld steps, %.2f s); time step ratio %.0f, wall time ratio %.1f; "
                "largest difference between the two %.3f %% of u_max\n",
                solverName.c_str(), model.c_str(), n, hOverDx, 100 * implicitRun.error,
                implicitRun.steps, implicitRun.iterations, implicitRun.seconds,
                100 * explicitRun.error, explicitRun.steps, explicitRun.seconds,
                double(explicitRun.steps) / double(implicitRun.steps),
                explicitRun.seconds / implicitRun.seconds, 100 * difference);
    EXPECT_LT(implicitRun.error, 0.02);
    EXPECT_LT(explicitRun.error, 0.02);
    EXPECT_LT(difference, 0.002);
    EXPECT_GE(explicitRun.steps, 50 * implicitRun.steps);
}

using Wcsph = wcsph::WcsphSolver<2, kernels::WendlandC2<2>>;
using Iisph = iisph::IisphSolver<2, kernels::WendlandC2<2>>;

} // namespace

TEST(ViscousPoiseuille, WcsphMorrisImplicitMatchesExplicitAndTheSteadyProfile) {
    compare<Wcsph>("wcsph", "morris", 20, 2.0);
}

TEST(ViscousPoiseuille, WcsphClearyImplicitMatchesExplicitAndTheSteadyProfile) {
    compare<Wcsph>("wcsph", "cleary", 10, 1.3);
}

TEST(ViscousPoiseuille, IisphMorrisImplicitMatchesExplicitAndTheSteadyProfile) {
    compare<Iisph>("iisph", "morris", 20, 1.5);
}

TEST(ViscousPoiseuille, IisphClearyImplicitMatchesExplicitAndTheSteadyProfile) {
    compare<Iisph>("iisph", "cleary", 10, 1.3);
}
