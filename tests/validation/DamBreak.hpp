// SPDX-License-Identifier: Apache-2.0
#pragma once
// Measurements of the Martin & Moyce (1952) dam break (tutorials/*/damBreak2D) shared by the
// solvers' validation tests, against refdata/:
// - the surge front Z = x/a against T = t sqrt(2g/a) (Table 2), RMS relative error over T in
//   [1, 3], with the best shift of T in [0, 0.2] for the opening of the gate; the front is the
//   farthest fluid particle with at least 3 fluid neighbours within the kernel support (no lone
//   splashes);
// - the column height at the back wall h/(2a) against tau = t sqrt(g/a) (Table 6), largest
//   relative error over tau in [0.5, 2.5], with its sign and the tau where it is (the tests print
//   them: the WCSPH runs' largest is at tau 1.84, the column 4.9 % low, doc/validation.md).

#include "RefData.hpp"
#include "ValidationCase.hpp"
#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"

#include <cmath>
#include <ostream>
#include <vector>

namespace sluice::validation {

struct DamBreakErrors {
    double frontUnshifted = 0.0; ///< RMS relative error of the front, no shift
    double front = 0.0;          ///< the same with the best shift
    double shift = 0.0;          ///< that shift of T
    double columnSigned = 0.0;   ///< the column height's largest relative error, signed
    double columnTau = 0.0;      ///< the tau of Table 6 where it is
    /// The largest relative error of the column height.
    double column() const { return std::abs(columnSigned); }
};

class DamBreakHistory {
public:
    static constexpr double a = 0.05715, g = 9.81, dx = a / 40.0;

    explicit DamBreakHistory(double supportRadius)
        : support_(supportRadius) {}

    void sample(const particles::ParticleSet<2>& set, double t) {
        std::vector<Eigen::Vector2d> fluid;
        for (std::size_t i = 0; i < set.size(); ++i) {
            if (set.kindOf(i) == particles::Kind::fluid) {
                fluid.push_back(set.position[i]);
            }
        }
        particles::NeighbourSearch<2> search(support_);
        search.findNeighbours(fluid);
        double front = 0.0, column = 0.0;
        for (std::size_t i = 0; i < fluid.size(); ++i) {
            if (search.neighbours(i).size() < 3) {
                continue; // a lone splash
            }
            front = std::max(front, fluid[i].x());
            if (fluid[i].x() < 2.0 * dx) {
                column = std::max(column, fluid[i].y());
            }
        }
        T_.push_back(t * std::sqrt(2.0 * g / a));
        Z_.push_back(front / a);
        tau_.push_back(t * std::sqrt(g / a));
        height_.push_back(column / (2.0 * a));
    }

    DamBreakErrors errors() const {
        auto table2 = readRefData("dambreak2d_surge_front_martin_moyce1952_table2.csv");
        const auto& Tm = table2["T_ocellaris"];
        const auto& Zm = table2["Z_ocellaris"];
        const auto frontError = [&](double shift) {
            double sum = 0.0;
            int n = 0;
            for (std::size_t i = 0; i < Tm.size(); ++i) {
                if (Tm[i] >= 1.0 && Tm[i] <= 3.0) {
                    const double z = interpolate(T_, Z_, Tm[i] - shift);
                    sum += std::pow((z - Zm[i]) / Zm[i], 2);
                    ++n;
                }
            }
            return std::sqrt(sum / n);
        };
        DamBreakErrors e;
        e.frontUnshifted = frontError(0.0);
        e.front = e.frontUnshifted;
        for (int k = 1; k <= 20; ++k) {
            const double err = frontError(0.01 * k);
            if (err < e.front) {
                e.front = err;
                e.shift = 0.01 * k;
            }
        }
        auto table6 = readRefData("dambreak2d_column_height_martin_moyce1952_table6.csv");
        for (std::size_t i = 0; i < table6["tau"].size(); ++i) {
            const double t = table6["tau"][i];
            if (t >= 0.5 && t <= 2.5) {
                const double h = interpolate(tau_, height_, t);
                const double error = (h - table6["eta"][i]) / table6["eta"][i];
                if (std::abs(error) > e.column()) {
                    e.columnSigned = error;
                    e.columnTau = t;
                }
            }
        }
        return e;
    }

private:
    double support_;
    std::vector<double> T_{0.0}, Z_{1.0}, tau_{0.0}, height_{1.0};
};

/// Runs a dam-break solver to t = 0.2 s, sampling every 5 ms, and measures it; the solver's
/// exit status is in `status` (0 when it ran through).
template <class Solver>
DamBreakErrors runDamBreak(Solver& solver, std::ostream& log, int& status) {
    DamBreakHistory history(solver.kernel().supportRadius());
    status = run(solver, 0.2, 0.005, log, [&](double t, bool sample) {
        if (sample) {
            history.sample(solver.particles(), t);
        }
    });
    return history.errors();
}

} // namespace sluice::validation
