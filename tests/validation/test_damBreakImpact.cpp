// SPDX-License-Identifier: Apache-2.0
// tutorials/wcsph/damBreakImpact2D as a test (issue 20, item 3): a column H = 0.6 m high and 2H
// long breaks against the far wall of a tank 5.366 H long, at H/dx 40. The wallPressure sensors
// on that wall are compared, in T = t sqrt(g/H) and p / (rho g H), with refdata/:
// - De Courcy et al. (2024), delta-SPH at H/dx 400, at 6, 30, 60 and 160 mm above the floor:
//   the plateau (the mean over T in [4.5, 5.7]) within 10 % at each, for both solvers (the aim
//   of the issue; measured within 3 % for WCSPH and 6 % for IISPH);
// - Buchner (2002), experiment, at 160 mm (P1) and 584 mm (P2), and Marrone et al. (2011):
//   recorded for doc/validation.md with the arrival, the first peak and the oscillation about
//   the 0.1-T running mean, none of them tested (see the tutorial's README: the P1 curves of
//   Buchner and Marrone match this run's pressure 0.10-0.11 m above the floor, not at 160 mm,
//   and the oscillation is above the 0.05 rho g H).
// The figures are those of the tutorial's plotPressure.py, defined there.

#include "RefData.hpp"
#include "ValidationCase.hpp"
#include "ValidationResults.hpp"
#include "kernels/WendlandC2.hpp"
#include "solvers/iisph/IisphSolver.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

using namespace sluice;

namespace {

constexpr double H = 0.6, g = 9.81, rho0 = 1000.0;

struct Curve {
    std::vector<double> T, p; ///< T = t sqrt(g/H), p / (rho g H), T ascending
};

struct Figures {
    double arrival, peak, plateau, oscillation;
};

/// The centred 0.1-T running mean of the samples at each sample.
std::vector<double> runningMean(const Curve& c) {
    std::vector<double> sums(c.p.size() + 1, 0.0);
    std::partial_sum(c.p.begin(), c.p.end(), sums.begin() + 1);
    std::vector<double> mean(c.p.size());
    for (std::size_t i = 0; i < c.p.size(); ++i) {
        const auto lo = std::lower_bound(c.T.begin(), c.T.end(), c.T[i] - 0.05) - c.T.begin();
        const auto hi = std::upper_bound(c.T.begin(), c.T.end(), c.T[i] + 0.05) - c.T.begin();
        mean[i] = (sums[hi] - sums[lo]) / static_cast<double>(hi - lo);
    }
    return mean;
}

/// arrival: first T at which the running mean reaches 0.1; peak: its largest value before
/// T = 3.5; plateau: the mean over T in [4.5, 5.7]; oscillation: the RMS about the running mean
/// over T in [2.6, 5.7].
Figures figures(const Curve& c) {
    const auto m = runningMean(c);
    Figures f{std::nan(""), -1e300, 0.0, 0.0};
    for (std::size_t i = 0; i < m.size(); ++i) {
        if (m[i] >= 0.1) {
            f.arrival =
                i == 0 ? c.T[0]
                       : c.T[i - 1] + (0.1 - m[i - 1]) * (c.T[i] - c.T[i - 1]) / (m[i] - m[i - 1]);
            break;
        }
    }
    int plateau = 0, after = 0;
    for (std::size_t i = 0; i < m.size(); ++i) {
        if (c.T[i] < 3.5) {
            f.peak = std::max(f.peak, m[i]);
        }
        if (c.T[i] >= 4.5 && c.T[i] <= 5.7) {
            f.plateau += c.p[i];
            ++plateau;
        }
        if (c.T[i] >= 2.6 && c.T[i] <= 5.7) {
            f.oscillation += std::pow(c.p[i] - m[i], 2);
            ++after;
        }
    }
    f.plateau /= plateau;
    f.oscillation = std::sqrt(f.oscillation / after);
    return f;
}

/// A curve of refdata/ (column `column`: p_over_rhogH in every file but Marrone's), its rows
/// ordered by T (stable: digitised files repeat some T), empty cells dropped.
Curve reference(const std::string& file, const std::string& column = "p_over_rhogH") {
    auto table = validation::readRefData(file);
    std::vector<std::size_t> order(table["T"].size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return table["T"][a] < table["T"][b]; });
    Curve c;
    for (const auto i : order) {
        if (!std::isnan(table[column][i])) {
            c.T.push_back(table["T"][i]);
            c.p.push_back(table[column][i]);
        }
    }
    return c;
}

struct Sensor {
    const char* name; ///< its height, for the figures' names
    const char* file; ///< its reference
};
// The columns of the tutorial's function object `wall`, in its order.
const std::vector<Sensor> sensors{
    {"6mm", "dambreak2d_decourcy2024_deltaSPH_pressure_P1.csv"},
    {"30mm", "dambreak2d_decourcy2024_deltaSPH_pressure_P2.csv"},
    {"60mm", "dambreak2d_decourcy2024_deltaSPH_pressure_P3.csv"},
    {"160mm", "dambreak2d_decourcy2024_deltaSPH_pressure_P4.csv"},
    {"584mm", "dambreak2d_buchner2002_pressure_P2_trixi.csv"},
};

void record(const std::string& prefix, const Figures& f) {
    validation::recordFigure("damBreakImpact", prefix + ".arrival", f.arrival);
    validation::recordFigure("damBreakImpact", prefix + ".peak", f.peak);
    validation::recordFigure("damBreakImpact", prefix + ".plateau", f.plateau);
    validation::recordFigure("damBreakImpact", prefix + ".oscillation", f.oscillation);
}

template <class Solver>
void runAndCompare(const std::string& solverName, bool shifting = false) {
    const std::string label = solverName + (shifting ? "Shifted" : "");
    validation::ValidationCase c("wcsph/damBreakImpact2D", "damBreakImpact" + label);
    c.set("system/sphDict", "solver", solverName);
    if (shifting) {
        c.set("system/sphDict", "particleShifting", "{model: sun}");
    }
    c.generate<2>();
    std::stringstream log;
    Solver solver(c.load<2>(solverName), log);
    // T = 5.8: past the plateau's window.
    const double endTime = 5.8 / std::sqrt(g / H);
    const int rc = validation::run(solver, endTime, endTime, log, [](double, bool) {});
    ASSERT_EQ(rc, 0) << log.str();

    const auto rows = validation::readRows(c.dir(), "wall", "pressure");
    ASSERT_FALSE(rows.empty());
    ASSERT_EQ(rows.front().size(), sensors.size() + 1);
    for (std::size_t s = 0; s < sensors.size(); ++s) {
        Curve ours;
        for (const auto& row : rows) {
            ours.T.push_back(row[0] * std::sqrt(g / H));
            ours.p.push_back(std::isnan(row[s + 1]) ? 0.0 : row[s + 1] / (rho0 * g * H));
        }
        const Figures f = figures(ours);
        const Figures r = figures(reference(sensors[s].file));
        record(label + "." + sensors[s].name, f);
        record(std::string("reference.") + sensors[s].name, r);
        std::printf("damBreakImpact2D %s, %s: arrival T %.3f (reference %.3f), peak %.3f (%.3f), "
                    "plateau %.3f (%.3f, %+.1f %%), oscillation %.3f (%.3f)\n",
                    label.c_str(), sensors[s].name, f.arrival, r.arrival, f.peak, r.peak, f.plateau,
                    r.plateau, 100.0 * (f.plateau / r.plateau - 1.0), f.oscillation, r.oscillation);
        if (s < 4) { // De Courcy's sensors
            EXPECT_LT(std::abs(f.plateau / r.plateau - 1.0), 0.10) << sensors[s].name;
        }
    }
    // Buchner's experiment and Marrone's delta-SPH at 160 mm (P1), for the report.
    record("buchner.160mm", figures(reference("dambreak2d_buchner2002_pressure_P1_trixi.csv")));
    record("marrone40.160mm",
           figures(reference("dambreak2d_marrone2011_deltaSPH_pressure_P1_numerical.csv", "h40")));
}

} // namespace

TEST(DamBreakImpact, WcsphPlateausFollowDeCourcy) {
    runAndCompare<wcsph::WcsphSolver<2, kernels::WendlandC2<2>>>("wcsph");
}

TEST(DamBreakImpact, IisphPlateausFollowDeCourcy) {
    runAndCompare<iisph::IisphSolver<2, kernels::WendlandC2<2>>>("iisph");
}

// With particle shifting the jet up the far wall leaked through it at t = 0.79 s (T = 3.2) until
// the shift of a near-surface particle lost its component towards the walls
// (models/corrections/SunParticleShifting.hpp); measured since: plateaus +4.7, +3.1, +4.8 and
// +4.3 % off De Courcy's at 6, 30, 60 and 160 mm, and +6.0, +1.9, +4.1 and +3.6 % after the
// density loop's change of rounding (a3b5d94): the flow after the impact is chaotic.
TEST(DamBreakImpact, WcsphWithShiftingRunsThroughThePlateau) {
    runAndCompare<wcsph::WcsphSolver<2, kernels::WendlandC2<2>>>("wcsph", true);
}
