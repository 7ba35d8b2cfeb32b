// SPDX-License-Identifier: Apache-2.0
// Water at rest with every default of system/sphDict (issue 20, item 4; doc/theory.md §5.4,
// §5.5; doc/validation.md, "A tank at rest"):
//
// - LatticeStability: WCSPH particles on a periodic lattice under a uniform pressure of 4 kPa
//   (no gravity, no walls) seeded with a velocity noise of 1e-6 m/s. Where the linear analysis
//   of kernels/LatticeStability.hpp finds a growing mode, the solver's largest speed grows at
//   its rate (within 15 %); where it finds none (the default h/dx 1.39), it does not grow.
// - TankAtRest: water in a tank open at the top, started from the hydrostatic state, with the
//   default kernel, h/dx, lattice correction, viscosity, diffusion and walls, WCSPH (IISPH with
//   its defaults does not stay at rest yet: iisph/pressureSolve.hpp). Aims of issue 20:
//   the largest speed over 0.5 s <= t <= 1 s stays below 1 % of sqrt(g H), and the bottom
//   row's pressure averaged over the same time is within 0.5 % of the weight it carries
//   (g times the fluid mass above its centre, over the tank's floor area).
// - IisphVolume (issue 20, item 5): the mean density of the IISPH particles whose kernel support
//   is full stays within 0.2 % of rho0 through the dam break of tutorials/iisph/damBreak2D and
//   in the 2D tank at rest with the defaults. Full support: the smallest eigenvalue of
//   B_a = sum_b V_b (x_b - x_a) (x) grad_a W_ab is at least 0.9 (about 1/2 at a plane free
//   surface, 0.88 one row below it at h/dx 1.39), so the rows a free surface cuts, whose summed
//   density is short of rho0 without the water being expanded, are left out.

#include "ValidationCase.hpp"
#include "ValidationResults.hpp"
#include "kernels/LatticeStability.hpp"
#include "kernels/WendlandC2.hpp"
#include "particles/NeighbourSearch.hpp"
#include "solvers/iisph/IisphSolver.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

using namespace sluice;

namespace {

std::string periodicBox(double ratio) {
    return "solver: wcsph\ndimensions: 2\n"
           "domain: {min: [0, 0], max: [0.4, 0.4], periodic: [x, y]}\n"
           "kernel: {smoothingLengthRatio: " +
           validation::exact(ratio) +
           "}\n"
           "equationOfState: {backgroundPressure: 4000}\n"
           "time: {endTime: 1.0, writeInterval: 0.1}\n";
}

struct Growth {
    double predicted; ///< [1/s]
    double measured;  ///< [1/s]: the slope of log(max speed) from 1e-5 to 1e-3 m/s; 0: none
    double finalSpeed;
};

Growth latticeGrowth(double ratio) {
    const double dx = 0.01, rho0 = 1000.0, c0 = 28.0, P = 4000.0;
    validation::ValidationCase c(
        "latticeStability",
        {{"system/sphDict", periodicBox(ratio)},
         {"system/particleDict", "dimensions: 2\nparticleSpacing: 0.01\nregions:\n  - name: water\n"
                                 "    kind: fluid\n    box: {min: [0, 0], max: [0.4, 0.4]}\n"},
         {"constant/fluidProperties", "density: 1000\nkinematicViscosity: 1.0e-6\nsoundSpeed: 28\n"
                                      "gravity: [0, 0]\n"}});
    c.generate<2>();
    auto data = c.load<2>();
    std::mt19937 random(1);
    std::normal_distribution<double> noise(0.0, 1e-6);
    for (auto& v : data.start.particles.velocity) {
        v = Eigen::Vector2d(noise(random), noise(random));
    }
    std::stringstream log;
    wcsph::WcsphSolver<2, kernels::WendlandC2<2>> solver(std::move(data), log);
    const kernels::WendlandC2<2> W(ratio * dx);
    Growth g{kernels::latticeInstability<2>(W, dx, P, rho0, c0,
                                            1.0 / kernels::latticeGradientMoment<2>(W, dx))
                 .growthRate,
             0.0, 0.0};
    // The rate: a least-squares slope of log(max speed) over the steps where it is between
    // 1e-4 and 3e-3 m/s, after 4.6 e-foldings of the fastest mode (so that it dominates the
    // seed's slower ones) and before the flow turns nonlinear (it saturates near 0.1 m/s).
    double n = 0.0, st = 0.0, sy = 0.0, stt = 0.0, sty = 0.0;
    const int rc = validation::run(solver, 1.0, 0.1, log, [&](double t, bool) {
        double speed = 0.0;
        for (const auto& v : solver.particles().velocity) {
            speed = std::max(speed, v.norm());
        }
        if (speed > 1e-4 && speed < 3e-3) {
            const double y = std::log(speed);
            n += 1.0, st += t, sy += y, stt += t * t, sty += t * y;
        }
        g.finalSpeed = speed;
    });
    EXPECT_EQ(rc, 0) << log.str();
    if (n > 10.0) {
        g.measured = (n * sty - st * sy) / (n * stt - st * st);
    }
    return g;
}

struct Rest {
    double maxSpeed;    ///< the largest fluid speed over 0.5 s <= t <= 1 s [m/s]
    double bottomError; ///< bottom row's mean pressure over the weight it carries, minus 1
    double speedScale;  ///< sqrt(g H) [m/s]
};

/// The files of the tank of issue 20 item 4: 2D 0.4 x 0.4 m of water at dx 1 cm; 3D 0.4 x 0.2 m,
/// 0.3 m deep, 16 particles over the depth. Only the solver and the particles are given.
/// An ASCII STL of the closed box [lo, hi], its triangles facing out (issue 17's surface walls).
std::string boxStl(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    std::string out = "solid box\n";
    const auto corner = [&](int i, int j, int k) {
        return Eigen::Vector3d(i ? hi.x() : lo.x(), j ? hi.y() : lo.y(), k ? hi.z() : lo.z());
    };
    for (int axis = 0; axis < 3; ++axis) {
        for (int side = 0; side < 2; ++side) {
            // The face's four corners in order round it.
            std::array<Eigen::Vector3d, 4> q;
            for (int c = 0; c < 4; ++c) {
                int ijk[3];
                ijk[axis] = side;
                ijk[(axis + 1) % 3] = (c == 1 || c == 2) ? 1 : 0;
                ijk[(axis + 2) % 3] = c >= 2 ? 1 : 0;
                q[c] = corner(ijk[0], ijk[1], ijk[2]);
            }
            Eigen::Vector3d outward = Eigen::Vector3d::Zero();
            outward[axis] = side ? 1.0 : -1.0;
            for (const auto& t : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
                Eigen::Vector3d a = q[t[0]], b = q[t[1]], c = q[t[2]];
                if ((b - a).cross(c - a).dot(outward) < 0.0) {
                    std::swap(b, c);
                }
                out += "facet normal " + validation::exact(outward.x()) + " " +
                       validation::exact(outward.y()) + " " + validation::exact(outward.z()) +
                       "\nouter loop\n";
                for (const auto& v : {a, b, c}) {
                    out += "vertex " + validation::exact(v.x()) + " " + validation::exact(v.y()) +
                           " " + validation::exact(v.z()) + "\n";
                }
                out += "endloop\nendfacet\n";
            }
        }
    }
    return out + "endsolid box\n";
}

template <int Dim>
std::map<std::string, std::string> tankFiles(const std::string& solverName, bool hydrostatic,
                                             bool surfaceWalls = false) {
    const double dx = Dim == 2 ? 0.01 : 0.01875;
    const std::string box =
        Dim == 2 ? "{min: [0, 0], max: [0.4, 0.4]}" : "{min: [0, 0, 0], max: [0.4, 0.2, 0.3]}";
    const std::string walls = Dim == 2 ? "{min: [0, 0], max: [0.4, 0.5], layers: 4, open: [ymax]}"
                                       : "{min: [0, 0, 0], max: [0.4, 0.2, 0.4], layers: 4, "
                                         "open: [zmax]}";
    const std::string gravity = Dim == 2 ? "[0, -9.81]" : "[0, 0, -9.81]";
    // surfaceWalls (3D): the tank a closed box surface, constant/geometry/tank.stl, lined by
    // 4 layers outside it (its lid stays 0.1 m above the water).
    const std::string tank =
        surfaceWalls ? "surface: {file: tank.stl, fill: shell, layers: 4, side: outside}"
                     : "boxWalls: " + walls;
    std::map<std::string, std::string> files{
        {"system/sphDict", "solver: " + solverName + "\ndimensions: " + std::to_string(Dim) +
                               "\ntime: {endTime: 1.0, writeInterval: 0.1}\n"},
        {"system/particleDict",
         "dimensions: " + std::to_string(Dim) + "\nparticleSpacing: " + validation::exact(dx) +
             "\nregions:\n  - name: water\n    kind: fluid\n    box: " + box +
             (hydrostatic ? "\n    hydrostatic: true" : "") +
             "\n  - name: tank\n    kind: wall\n    " + tank + "\n"},
        {"constant/fluidProperties", "density: 1000\nkinematicViscosity: 1.0e-6\n"
                                     "soundSpeed: auto\ngravity: " +
                                         gravity + "\n"}};
    if (surfaceWalls) {
        files["constant/geometry/tank.stl"] =
            boxStl(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.4, 0.2, 0.4));
    }
    return files;
}

/// The tank at rest with the solver Solver of name solverName, started from the hydrostatic
/// state, with the given keys of system/sphDict set (for IISPH, also the mean sweeps a step).
template <int Dim, class Solver>
Rest tankAtRest(const std::string& solverName, bool surfaceWalls = false,
                const std::vector<std::pair<std::string, std::string>>& sphDict = {},
                double* sweepsPerStep = nullptr) {
    const double H = Dim == 2 ? 0.4 : 0.3, dx = Dim == 2 ? 0.01 : 0.01875, g = 9.81;
    std::string name =
        "tankAtRest_" + solverName + std::to_string(Dim) + (surfaceWalls ? "_surface" : "");
    for (const auto& [key, value] : sphDict) {
        name += "_" + key.substr(key.rfind('.') + 1) + value;
    }
    validation::ValidationCase c(name, tankFiles<Dim>(solverName, true, surfaceWalls));
    for (const auto& [key, value] : sphDict) {
        c.set("system/sphDict", key, value);
    }
    c.generate<Dim>();
    std::stringstream log;
    Solver solver(c.load<Dim>(solverName), log);
    const auto* set = &solver.particles();
    double maxSpeed = 0.0, pressureSum = 0.0, weightSum = 0.0, sweeps = 0.0, steps = 0.0;
    const int rc = validation::run(solver, 1.0, 0.1, log, [&](double t, bool) {
        if constexpr (requires { solver.lastSolve().iterations; }) {
            sweeps += solver.lastSolve().iterations;
            steps += 1.0;
        }
        if (t < 0.5 - 1e-9) {
            return;
        }
        double low = 1e9;
        for (std::size_t i = 0; i < set->size(); ++i) {
            if (set->kindOf(i) == particles::Kind::fluid) {
                low = std::min(low, set->position[i][Dim - 1]);
                maxSpeed = std::max(maxSpeed, set->velocity[i].norm());
            }
        }
        double rowPressure = 0.0, rowMass = 0.0, mass = 0.0, rowCount = 0.0;
        for (std::size_t i = 0; i < set->size(); ++i) {
            if (set->kindOf(i) != particles::Kind::fluid) {
                continue;
            }
            mass += set->mass[i];
            if (set->position[i][Dim - 1] < low + 0.5 * dx) {
                rowPressure += set->pressure[i];
                rowMass += set->mass[i];
                rowCount += 1.0;
            }
        }
        pressureSum += rowPressure / rowCount;
        weightSum += g * (mass - 0.5 * rowMass) / (rowCount * std::pow(dx, Dim - 1));
    });
    EXPECT_EQ(rc, 0) << log.str();
    if (sweepsPerStep != nullptr) {
        *sweepsPerStep = sweeps / steps;
    }
    return {maxSpeed, pressureSum / weightSum - 1.0, std::sqrt(g * H)};
}

template <int Dim>
Rest wcsphTankAtRest(bool surfaceWalls = false) {
    return tankAtRest<Dim, wcsph::WcsphSolver<Dim, kernels::WendlandC2<Dim>>>("wcsph",
                                                                              surfaceWalls);
}

/// The mean density of the fluid particles with full support (see above), and how many.
template <int Dim, class Kernel>
std::pair<double, std::size_t> interiorDensity(const particles::ParticleSet<Dim>& set,
                                               const Kernel& W) {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    using Mat = Eigen::Matrix<double, Dim, Dim>;
    particles::NeighbourSearch<Dim> search(W.supportRadius());
    search.findNeighbours(set.position);
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t a = 0; a < set.size(); ++a) {
        if (set.kindOf(a) != particles::Kind::fluid) {
            continue;
        }
        Mat B = Mat::Zero();
        for (const auto b : search.neighbours(a)) {
            const Vec r = set.position[a] - set.position[b];
            B -= (set.mass[b] / set.density[b] * W.F(r.norm())) * r * r.transpose();
        }
        if (Eigen::SelfAdjointEigenSolver<Mat>(B, Eigen::EigenvaluesOnly).eigenvalues()(0) >= 0.9) {
            sum += set.density[a];
            ++count;
        }
    }
    return {sum / static_cast<double>(count), count};
}

} // namespace

TEST(LatticeStability, SolverGrowsAtThePredictedRate) {
    for (const double ratio : {1.3, 1.5}) {
        const auto g = latticeGrowth(ratio);
        std::printf("h/dx %.2f: predicted %.1f /s, measured %.1f /s\n", ratio, g.predicted,
                    g.measured);
        validation::recordFigure("latticeStability",
                                 "h/dx=" + validation::exact(ratio) + ".predicted", g.predicted);
        validation::recordFigure("latticeStability",
                                 "h/dx=" + validation::exact(ratio) + ".measured", g.measured);
        EXPECT_GT(g.predicted, 10.0) << ratio;
        EXPECT_NEAR(g.measured, g.predicted, 0.15 * g.predicted) << ratio;
    }
    const auto stable = latticeGrowth(1.39);
    std::printf("h/dx 1.39: predicted %.1f /s, largest speed after 1 s %.2g m/s\n",
                stable.predicted, stable.finalSpeed);
    validation::recordFigure("latticeStability", "h/dx=1.39.finalSpeed", stable.finalSpeed);
    EXPECT_EQ(stable.predicted, 0.0);
    EXPECT_LT(stable.finalSpeed, 1e-5); // the 1e-6 m/s noise, not grown
}

TEST(TankAtRest, WcsphWithTheDefaults) {
    for (const int dim : {2, 3}) {
        const auto r = dim == 2 ? wcsphTankAtRest<2>() : wcsphTankAtRest<3>();
        std::printf("WCSPH %dD: max speed %.4f m/s (%.2f %% of sqrt(gH)), bottom pressure "
                    "%+.3f %% of the weight\n",
                    dim, r.maxSpeed, 100 * r.maxSpeed / r.speedScale, 100 * r.bottomError);
        const std::string key = "wcsph." + std::to_string(dim) + "D.";
        validation::recordFigure("tankAtRest", key + "speedPercent",
                                 100 * r.maxSpeed / r.speedScale);
        validation::recordFigure("tankAtRest", key + "bottomErrorPercent", 100 * r.bottomError);
        EXPECT_LT(r.maxSpeed, 0.01 * r.speedScale) << dim;
        EXPECT_LT(std::abs(r.bottomError), 0.005) << dim;
    }
}

// IISPH in the 2D tank, solved to a mean density error of 1e-4 instead of the default 1e-3.
// From half the last pressure (warmStart 0.5) a solve stopped at 1e-3 leaves a pressure error
// that varies slowly in space, which the density error cannot see (iisph/pressureSolve.hpp): the
// tank moves at 0.196 m/s (doc/validation.md). Solved to 1e-4 it stays at rest, with plain
// sweeps and with the Chebyshev step (chebyshev 0.97), which needs about a quarter of their
// sweeps (the bound: less than 0.4).
TEST(TankAtRest, IisphSolvedToOneInTenThousandWithAndWithoutChebyshevSteps) {
    using Solver = iisph::IisphSolver<2, kernels::WendlandC2<2>>;
    double plainSweeps = 0.0, chebyshevSweeps = 0.0;
    const auto plain = tankAtRest<2, Solver>(
        "iisph", false, {{"pressureSolver.maxDensityError", "1.0e-4"}}, &plainSweeps);
    const auto chebyshev = tankAtRest<2, Solver>(
        "iisph", false,
        {{"pressureSolver.maxDensityError", "1.0e-4"}, {"pressureSolver.chebyshev", "0.97"}},
        &chebyshevSweeps);
    for (const auto& [name, r, sweeps] :
         {std::tuple{"plain sweeps", plain, plainSweeps},
          std::tuple{"chebyshev 0.97", chebyshev, chebyshevSweeps}}) {
        std::printf("IISPH 2D, maxDensityError 1e-4, %s: max speed %.4f m/s (%.2f %% of "
                    "sqrt(gH)), bottom pressure %+.3f %% of the weight, %.1f sweeps a step\n",
                    name, r.maxSpeed, 100 * r.maxSpeed / r.speedScale, 100 * r.bottomError, sweeps);
        EXPECT_LT(r.maxSpeed, 0.01 * r.speedScale) << name;
        EXPECT_LT(std::abs(r.bottomError), 0.005) << name;
    }
    validation::recordFigure("tankAtRest", "iisph.2D.tight.speedPercent",
                             100 * plain.maxSpeed / plain.speedScale);
    validation::recordFigure("tankAtRest", "iisph.2D.chebyshev.speedPercent",
                             100 * chebyshev.maxSpeed / chebyshev.speedScale);
    validation::recordFigure("tankAtRest", "iisph.2D.tight.bottomErrorPercent",
                             100 * plain.bottomError);
    validation::recordFigure("tankAtRest", "iisph.2D.chebyshev.bottomErrorPercent",
                             100 * chebyshev.bottomError);
    validation::recordFigure("tankAtRest", "iisph.2D.tight.sweeps", plainSweeps);
    validation::recordFigure("tankAtRest", "iisph.2D.chebyshev.sweeps", chebyshevSweeps);
    EXPECT_LT(chebyshevSweeps, 0.4 * plainSweeps);
}

// Issue 17: the 3D tank's walls from a closed box surface (an STL file, 4 layers outside it)
// instead of boxWalls: the same bottom pressure within 0.5 %, and as still.
TEST(TankAtRest, ASurfaceTankGivesTheBoxTanksBottomPressure) {
    const auto box = wcsphTankAtRest<3>();
    const auto surface = wcsphTankAtRest<3>(true);
    std::printf("WCSPH 3D tank from tank.stl: bottom pressure %+.3f %% of the weight (box walls "
                "%+.3f %%), max speed %.4f m/s (box walls %.4f m/s)\n",
                100 * surface.bottomError, 100 * box.bottomError, surface.maxSpeed, box.maxSpeed);
    EXPECT_LT(std::abs((1.0 + surface.bottomError) / (1.0 + box.bottomError) - 1.0), 0.005);
    EXPECT_LT(surface.maxSpeed, 0.01 * surface.speedScale);
}

TEST(IisphVolume, InteriorKeepsTheRestDensityInTheDamBreakAndTheTank) {
    std::size_t fewest = 1 << 30;
    // The largest |rho / rho0 - 1| of the interior over the samples of an IISPH run of c.
    const auto worstDeviation = [&](validation::ValidationCase& c, double endTime,
                                    double interval) {
        c.generate<2>();
        std::stringstream log;
        iisph::IisphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>("iisph"), log);
        double worst = 0.0;
        const int rc = validation::run(solver, endTime, interval, log, [&](double, bool sample) {
            if (sample) {
                const auto [rho, count] = interiorDensity(solver.particles(), solver.kernel());
                worst = std::max(worst, std::abs(rho / 1000.0 - 1.0));
                fewest = std::min(fewest, count);
            }
        });
        EXPECT_EQ(rc, 0) << log.str();
        return worst;
    };
    validation::ValidationCase damBreak("iisph/damBreak2D", "iisphVolume_damBreak");
    const double worstDamBreak = worstDeviation(damBreak, 0.2, 0.01);
    const std::size_t fewestDamBreak = fewest;
    validation::ValidationCase tank("iisphVolume_tank", tankFiles<2>("iisph", false));
    const double worstTank = worstDeviation(tank, 1.0, 0.05);
    std::printf("IISPH interior density: dam break within %.3f %% of rho0 (at least %zu of 3200 "
                "particles interior), tank within %.3f %%\n",
                100 * worstDamBreak, fewestDamBreak, 100 * worstTank);
    validation::recordFigure("iisphVolume", "damBreakPercent", 100 * worstDamBreak);
    validation::recordFigure("iisphVolume", "tankPercent", 100 * worstTank);
    EXPECT_GT(fewestDamBreak, 2000u); // most of the water is interior: the measure covers the bulk
    EXPECT_LT(worstDamBreak, 0.002);
    EXPECT_LT(worstTank, 0.002);
}
