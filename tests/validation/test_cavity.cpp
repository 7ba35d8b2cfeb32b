// SPDX-License-Identifier: Apache-2.0
// tutorials/wcsph/lidDrivenCavity2D as a test: the lid-driven cavity at Re = 100 (U = 1 m/s,
// L = 1 m, nu = 0.01 m^2/s, c0 = 10 U), WCSPH with particle shifting, Wendland C2 at h/dx 2,
// L/dx = 40 (the tutorial: 50), to t = 8 L/U, against Ghia, Ghia & Shin (1982), Tables I and II
// (refdata/ghia1982_cavity_*.csv): u on the vertical centreline and v on the horizontal one,
// taken by the probes function object at Ghia's own points inside the cavity, each within 5 %
// of U (RMS over the points). The mean density error is recorded, not asserted: particle
// shifting moves particles without changing their densities, and in this closed box the mean
// density creeps up (1.1 % by t = 8 L/U; doc/validation.md, known limits). The lid is a
// `kind: wall` region with a velocity: it stays put while its surface slides at U. The profiles go
// to <build>/validation/cavity.

#include "RefData.hpp"
#include "ValidationCase.hpp"
#include "ValidationResults.hpp"
#include "kernels/WendlandC2.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

using namespace sluice;
using validation::exact;

namespace {

std::string pointList(const std::vector<double>& along, bool vertical) {
    std::string s = "[";
    for (std::size_t i = 0; i < along.size(); ++i) {
        s += (i ? ", [" : "[") +
             (vertical ? "0.5, " + exact(along[i]) : exact(along[i]) + ", 0.5") + "]";
    }
    return s + "]";
}

} // namespace

TEST(LidDrivenCavity, Re100CentrelineVelocitiesMatchGhia) {
    const int n = 40;
    const double dx = 1.0 / n, t = 4 * dx, endTime = 8.0;
    // Ghia's points strictly inside the cavity (the ends are the walls).
    auto inside = [](const std::vector<double>& x, const std::vector<double>& f) {
        std::vector<double> xs, fs;
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (x[i] > 0.0 && x[i] < 1.0) {
                xs.push_back(x[i]);
                fs.push_back(f[i]);
            }
        }
        return std::pair{xs, fs};
    };
    auto gu = validation::readRefData("ghia1982_cavity_u_vertical_centreline.csv");
    auto gv = validation::readRefData("ghia1982_cavity_v_horizontal_centreline.csv");
    const auto [ys, uGhia] = inside(gu["y"], gu["u_Re100"]);
    const auto [xs, vGhia] = inside(gv["x"], gv["v_Re100"]);

    validation::ValidationCase c("wcsph/lidDrivenCavity2D", "cavity");
    c.set("system/particleDict", "particleSpacing", exact(dx));
    c.set("system/particleDict", "regions",
          "[{name: liquid, kind: fluid, box: {min: [0, 0], max: [1, 1]}}, {name: cavity, kind: "
          "wall, boxWalls: {min: [0, 0], max: [1, 1], layers: 4, open: [ymax]}}, {name: lid, "
          "kind: wall, box: {min: [" +
              exact(-t) + ", 1], max: [" + exact(1 + t) + ", " + exact(1 + t) +
              "]}, velocity: [1, 0]}]");
    c.set("system/sphDict", "time.endTime", exact(endTime));
    c.set("system/sphDict", "functions",
          "{u: {type: probes, fields: [velocity], points: " + pointList(ys, true) +
              ", writeInterval: 1}, v: {type: probes, fields: [velocity], points: " +
              pointList(xs, false) + ", writeInterval: 1}}");
    c.generate<2>();
    std::stringstream log;
    wcsph::WcsphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>(), log);
    ASSERT_EQ(validation::run(solver, endTime, endTime, log, [](double, bool) {}), 0) << log.str();

    const double densityError = solver.report().meanDensityError;
    std::printf("cavity: mean density error at t = %g L/U: %.3f %%\n", endTime, 100 * densityError);
    validation::recordFigure("cavity", "wcsph.L/dx=" + std::to_string(n) + ".meanDensityError",
                             densityError);
    const auto u = validation::readRows(c.dir(), "u", "velocity").back();
    const auto v = validation::readRows(c.dir(), "v", "velocity").back();
    ASSERT_EQ(u.size(), 1 + 3 * ys.size());
    ASSERT_EQ(v.size(), 1 + 3 * xs.size());
    EXPECT_NEAR(u[0], endTime, 1e-9);
    // One centreline against Ghia: the probes' component `k` at the points `at`.
    struct Profile {
        double rms = 0, largest = 0;
        std::vector<std::vector<double>> table;
    };
    const auto compare = [](const std::vector<double>& row, int k, const std::vector<double>& at,
                            const std::vector<double>& ghia) {
        Profile p;
        for (std::size_t i = 0; i < at.size(); ++i) {
            const double value = row[1 + 3 * i + k], e = value - ghia[i];
            p.rms += e * e;
            p.largest = std::max(p.largest, std::abs(e));
            p.table.push_back({at[i], value, ghia[i]});
        }
        p.rms = std::sqrt(p.rms / at.size());
        return p;
    };
    const Profile pu = compare(u, 0, ys, uGhia), pv = compare(v, 1, xs, vGhia);
    std::printf("cavity Re 100, L/dx %d, t = %g L/U: u on x = 0.5 RMS %.2f %% of U (max %.2f %%), "
                "v on y = 0.5 RMS %.2f %% (max %.2f %%), %zu and %zu of Ghia's points\n",
                n, endTime, 100 * pu.rms, 100 * pu.largest, 100 * pv.rms, 100 * pv.largest,
                ys.size(), xs.size());
    const std::string name = "wcsph.L/dx=" + std::to_string(n);
    validation::recordTable("cavity", "u_Re100", {"y", "u", "uGhia"}, pu.table);
    validation::recordTable("cavity", "v_Re100", {"x", "v", "vGhia"}, pv.table);
    validation::recordFigure("cavity", name + ".uRms", pu.rms);
    validation::recordFigure("cavity", name + ".vRms", pv.rms);
    validation::recordFigure("cavity", name + ".uMax", pu.largest);
    validation::recordFigure("cavity", name + ".vMax", pv.largest);
    EXPECT_LT(pu.rms, 0.05);
    EXPECT_LT(pv.rms, 0.05);
}
