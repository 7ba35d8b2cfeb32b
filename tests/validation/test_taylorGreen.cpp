// Taylor-Green vortex, 2D periodic, Re = 100 (U = 1 m/s, L = 1 m, nu = 0.01 m^2/s, c0 = 10 U),
// WCSPH with Sun et al.'s particle shifting (models/corrections/SunParticleShifting.hpp), Wendland
// C2 at h/dx = 2, Morris viscosity, Molteni-Colagrossi density diffusion, against
// refdata/analytic.py (taylor_green_kinetic_energy: KE / KE0 = exp(-4 nu k^2 t), max|v| =
// U exp(-2 nu k^2 t), k = 2 pi / L). At t = 2 L/U, where the kinetic energy has decayed to 4.2 %
// of its start, it is within 5 % at the finest of three resolutions (L/dx = 25, 50, 100), and
// the error falls with resolution. The particles start on the exact velocity and pressure
// fields (density from the Tait equation of state). Without shifting the vortex loses 90 % of
// its energy at L/dx = 25 (the lattice breaks up where the flow stretches it). The curves and
// figures go to <build>/validation/taylorGreen for doc/validation.md.
//
// IISPH is not in this test: its pressure solve clamps at zero (the free surface), and a
// version without the clamp (GMRES on the same system) let the vortex break up (the kinetic
// energy off by -78 to -99 % at L/dx 25); doc/validation.md lists it under known limits.

#include "ValidationCase.hpp"
#include "ValidationResults.hpp"
#include "kernels/WendlandC2.hpp"
#include "models/eos/TaitEquationOfState.hpp"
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

Errors run(int n) {
    validation::ValidationCase c(
        "taylorGreen" + std::to_string(n),
        {{"system/sphDict", "solver: wcsph\ndimensions: 2\ndomain: {min: [0, 0], max: [1, 1], "
                            "periodic: [x, y]}\nkernel: {type: wendlandC2, smoothingLengthRatio: "
                            "2}\nviscosity: {model: morris}\ndensityDiffusion: {model: "
                            "molteniColagrossi}\nparticleShifting: {model: sun}\ntime: {endTime: " +
                                exact(endTime) + ", writeInterval: 1}\n"},
         {"constant/fluidProperties", "density: 1\nkinematicViscosity: " + exact(nu) +
                                          "\nsoundSpeed: " + exact(c0) + "\ngravity: [0, 0]\n"}});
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
            const double rho = tait.density(p);
            set.add(x, v, rho, p, rho * dx * dx, particles::Kind::fluid, id++);
        }
    }
    io::writeTimeDirectory<2>(c.dir(), 0.0, set, dx);
    std::stringstream log;
    wcsph::WcsphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>(), log);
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
    const std::string name = "wcsph.L/dx=" + std::to_string(n);
    validation::recordTable("taylorGreen", "wcsph_" + std::to_string(n),
                            {"t", "ke", "keExact", "umax", "umaxExact"}, curve);
    validation::recordFigure("taylorGreen", name + ".keError", last.energy);
    validation::recordFigure("taylorGreen", name + ".umaxError", last.maxSpeed);
    validation::recordFigure("taylorGreen", name + ".steps", static_cast<double>(steps));
    std::printf("taylorGreen WCSPH + shifting, L/dx = %d: at t = 2 L/U kinetic energy %+.2f %%, "
                "max|v| %+.2f %% of the exact decay (%ld steps)\n",
                n, 100 * last.energy, 100 * last.maxSpeed, steps);
    return last;
}

} // namespace

TEST(TaylorGreen, WcsphWithShiftingDecaysAsTheExactSolutionAndConverges) {
    std::vector<double> errors;
    const std::vector<int> resolutions{25, 50, 100};
    for (const int n : resolutions) {
        errors.push_back(std::abs(run(n).energy));
    }
    for (std::size_t i = 1; i < errors.size(); ++i) {
        const double order = std::log(errors[i - 1] / errors[i]) /
                             std::log(double(resolutions[i]) / resolutions[i - 1]);
        std::printf("taylorGreen WCSPH: observed order of the energy error, L/dx %d to %d: %.2f\n",
                    resolutions[i - 1], resolutions[i], order);
        validation::recordFigure("taylorGreen",
                                 "wcsph.order." + std::to_string(resolutions[i - 1]) + "-" +
                                     std::to_string(resolutions[i]),
                                 order);
        EXPECT_LT(errors[i], errors[i - 1]);
    }
    EXPECT_LT(errors.back(), 0.05);
}
