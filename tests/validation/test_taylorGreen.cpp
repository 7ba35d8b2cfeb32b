// SPDX-License-Identifier: Apache-2.0
// Taylor-Green vortex, 2D periodic, Re = 100 (U = 1 m/s, L = 1 m, nu = 0.01 m^2/s), with Morris
// viscosity and Sun et al.'s particle shifting (models/corrections/SunParticleShifting.hpp),
// against refdata/analytic.py (taylor_green_kinetic_energy: KE / KE0 = exp(-4 nu k^2 t), max|v| =
// U exp(-2 nu k^2 t), k = 2 pi / L). At t = 2 L/U, where the kinetic energy has decayed to 4.2 %
// of its start, at three resolutions (L/dx = 25, 50, 100):
//   - WCSPH at c0 = 10 U, Wendland C2 at h/dx = 2, Molteni-Colagrossi density diffusion: within
//     5 % at the finest, and the error falls with resolution;
//   - IISPH with the projection of a periodic box (pressureSolver.freeSurface: false,
//     iisph/projectPressure.hpp), Wendland C2 at h/dx = 1.5, Morris's lattice correction
//     (models/viscosity/MorrisViscosity.hpp): the same criteria. Without the correction the
//     viscous term is 0.27 % too weak at any resolution and the error changed sign instead of
//     falling (-3.56, -0.55, +1.26 %).
// The particles start on the exact velocity and pressure fields. Without shifting the WCSPH
// vortex loses 90 % of its energy at L/dx = 25 (the lattice breaks up where the flow stretches
// it). The curves and figures go to <build>/validation/taylorGreen for doc/validation.md.

#include "ValidationCase.hpp"
#include "ValidationResults.hpp"
#include "kernels/WendlandC2.hpp"
#include "models/eos/TaitEquationOfState.hpp"
#include "solvers/iisph/IisphSolver.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

using namespace sluice;
using validation::exact;

namespace {

constexpr double U = 1.0, nu = 0.01, c0 = 10.0, endTime = 2.0;
const double k = 2.0 * std::numbers::pi;

double exactEnergy(double t) {
    return 0.25 * U * U * std::exp(-4.0 * nu * k * k * t);
}
double exactMaxSpeed(double t) {
    return U * std::exp(-2.0 * nu * k * k * t);
}

struct Errors {
    double energy;   ///< KE / KE_exact - 1 at t = 2 L/U
    double maxSpeed; ///< max|v| / U_exact - 1 at t = 2 L/U
};

const std::string fluidProperties = "density: 1\nkinematicViscosity: " + exact(nu) +
                                    "\nsoundSpeed: " + exact(c0) + "\ngravity: [0, 0]\n";
const std::string periodicBox = "dimensions: 2\ndomain: {min: [0, 0], max: [1, 1], periodic: [x, "
                                "y]}\n";

/// WCSPH: Wendland C2 at h/dx 2, Molteni-Colagrossi density diffusion, shifting at C = 1.
const std::string wcsphDict =
    "solver: wcsph\n" + periodicBox +
    "kernel: {type: wendlandC2, smoothingLengthRatio: 2}\nviscosity: {model: morris}\n"
    "densityDiffusion: {model: molteniColagrossi}\nparticleShifting: "
    "{model: sun}\ntime: {endTime: " +
    exact(endTime) + ", writeInterval: 1}\n";

/// IISPH: the projection of a periodic box (freeSurface: false), Wendland C2 at h/dx 1.5, a step
/// of h / (15 max|v|) (a particle moves h / 15 in it), and the shift at its largest stable C Ma,
/// 0.1, in every step (C = 3: IISPH's Ma is max|v| dt / (2h) = 1/30). Measured at L/dx 100:
/// with C = 1.5 the vortex blew up at t = 0.125 L/U; with steps of 0.002 s (0.13 h / U) at
/// t = 0.136 L/U, a particle's density error grown to 22 % first. Morris's eta^2 is 1e-4 dx^2
/// here, not 0.01 dx^2: that one weakens the nearest neighbours' viscous coupling by 1 %, and the
/// energy at L/dx 100 was +2.96 % off with it (+1.26 % now; -2.03 / +0.97 % at 25 / 50 then).
/// At h/dx 2 the errors were -1.54, -2.69 and +0.60 % at three times the run time.
const std::string iisphDict =
    "solver: iisph\n" + periodicBox +
    "kernel: {type: wendlandC2, smoothingLengthRatio: 1.5}\nviscosity: {model: morris, "
    "minimumDistanceFactor: 0.0001, latticeCorrection: true}\npressureSolver: {freeSurface: "
    "false}\nparticleShifting: {model: sun, coefficient: 3}\ntime: {endTime: " +
    exact(endTime) + ", writeInterval: 1, courantNumber: 0.0667, maxDeltaT: 0.01}\n";

/// The lattice of L/dx = n on the exact fields of t = 0 (WCSPH's density from the Tait equation
/// of state; IISPH's is rho0, the pressure its solve's first warm start).
template <class Solver>
Errors run(const std::string& solverName, int n) {
    const bool weaklyCompressible = solverName == "wcsph";
    validation::ValidationCase c("taylorGreen" + solverName + std::to_string(n),
                                 {{"system/sphDict", weaklyCompressible ? wcsphDict : iisphDict},
                                  {"constant/fluidProperties", fluidProperties}});
    const double dx = 1.0 / n;
    const eos::TaitEquationOfState tait(1.0, c0, 7.0);
    particles::ParticleSet<2> set;
    std::int64_t id = 0;
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector2d x((i + 0.5) * dx, (j + 0.5) * dx);
            const Eigen::Vector2d v(-U * std::cos(k * x.x()) * std::sin(k * x.y()),
                                    U * std::sin(k * x.x()) * std::cos(k * x.y()));
            const double p = -0.25 * U * U * (std::cos(2 * k * x.x()) + std::cos(2 * k * x.y()));
            const double rho = weaklyCompressible ? tait.density(p) : 1.0;
            set.add(x, v, rho, p, rho * dx * dx, particles::Kind::fluid, id++);
        }
    }
    io::writeTimeDirectory<2>(c.dir(), 0.0, set, dx);
    std::stringstream log;
    Solver solver(c.load<2>(solverName), log);
    std::vector<std::vector<double>> curve;
    Errors last{};
    const auto measure = [&](double t) {
        const auto& s = solver.particles();
        double energy = 0, mass = 0, maxSpeed2 = 0;
        for (std::size_t i = 0; i < s.size(); ++i) {
            energy += 0.5 * s.mass[i] * s.velocity[i].squaredNorm();
            mass += s.mass[i];
            maxSpeed2 = std::max(maxSpeed2, s.velocity[i].squaredNorm());
        }
        const double maxSpeed = std::sqrt(maxSpeed2);
        last = {energy / mass / exactEnergy(t) - 1.0, maxSpeed / exactMaxSpeed(t) - 1.0};
        curve.push_back({t, energy / mass / exactEnergy(0.0), exactEnergy(t) / exactEnergy(0.0),
                         maxSpeed / U, exactMaxSpeed(t) / U});
    };
    measure(0.0);
    long steps = 0;
    EXPECT_EQ(validation::run(solver, endTime, 0.05, log,
                              [&](double t, bool sample) {
                                  ++steps;
                                  if (sample) {
                                      measure(t);
                                  }
                              }),
              0)
        << log.str();
    const std::string name = solverName + ".L/dx=" + std::to_string(n);
    validation::recordTable("taylorGreen", solverName + "_" + std::to_string(n),
                            {"t", "ke", "keExact", "umax", "umaxExact"}, curve);
    validation::recordFigure("taylorGreen", name + ".keError", last.energy);
    validation::recordFigure("taylorGreen", name + ".umaxError", last.maxSpeed);
    validation::recordFigure("taylorGreen", name + ".steps", static_cast<double>(steps));
    std::printf("taylorGreen %s + shifting, L/dx = %d: at t = 2 L/U kinetic energy %+.2f %%, "
                "max|v| %+.2f %% of the exact decay (%ld steps)\n",
                solverName.c_str(), n, 100 * last.energy, 100 * last.maxSpeed, steps);
    return last;
}

/// The energy errors at the three resolutions, with their observed orders recorded.
template <class Solver>
std::vector<double> energyErrors(const std::string& solverName) {
    std::vector<double> errors;
    const std::vector<int> resolutions{25, 50, 100};
    for (const int n : resolutions) {
        errors.push_back(std::abs(run<Solver>(solverName, n).energy));
    }
    for (std::size_t i = 1; i < errors.size(); ++i) {
        const double order = std::log(errors[i - 1] / errors[i]) /
                             std::log(double(resolutions[i]) / resolutions[i - 1]);
        std::printf("taylorGreen %s: observed order of the energy error, L/dx %d to %d: %.2f\n",
                    solverName.c_str(), resolutions[i - 1], resolutions[i], order);
        validation::recordFigure("taylorGreen",
                                 solverName + ".order." + std::to_string(resolutions[i - 1]) + "-" +
                                     std::to_string(resolutions[i]),
                                 order);
    }
    return errors;
}

} // namespace

TEST(TaylorGreen, WcsphWithShiftingDecaysAsTheExactSolutionAndConverges) {
    const auto errors = energyErrors<wcsph::WcsphSolver<2, kernels::WendlandC2<2>>>("wcsph");
    for (std::size_t i = 1; i < errors.size(); ++i) {
        EXPECT_LT(errors[i], errors[i - 1]);
    }
    EXPECT_LT(errors.back(), 0.05);
}

TEST(TaylorGreen, IisphWithShiftingDecaysAsTheExactSolutionAndConverges) {
    const auto errors = energyErrors<iisph::IisphSolver<2, kernels::WendlandC2<2>>>("iisph");
    for (std::size_t i = 1; i < errors.size(); ++i) {
        EXPECT_LT(errors[i], errors[i - 1]);
    }
    EXPECT_LT(errors.back(), 0.05);
}
