// SPDX-License-Identifier: Apache-2.0
#pragma once
// WallMotion: the prescribed motion of a moving wall region (kind movingWall), given in its
// system/particleDict region, for paddles, gates and plates:
//
//   constant  v(t) = velocity (the region's `velocity:`; the default)
//   sinusoid  x(t) = x0 + A [sin(2 pi f t + phi) - sin(phi)],  v = 2 pi f A cos(2 pi f t + phi)
//   table     v(t) linear between the rows of `times` / `velocities`, held before the first
//             and after the last; x(t) its exact integral
//
// The solver moves the region's particles by the exact displacement of each step,
// x(t + dt) - x(t), and gives them v(t + dt) for the no-slip condition (and the stage's v(t)
// under ARKODE), and the wall treatments take its acceleration into account (Adami's
// pressure balances g - a_w). Constant motion drifts as any moving wall did.
//
// Example specification (system/particleDict):
//   - name: paddle
//     kind: movingWall
//     box: {min: [0, 0], max: [0.03, 0.5]}
//     motion: {type: sinusoid, amplitude: [0.05, 0], frequency: 0.8, phase: 0}
//   - name: gate
//     kind: movingWall
//     box: {min: [0.5, 0], max: [0.52, 0.4]}
//     motion: {type: table, times: [0, 0.1, 10], velocities: [[0, 0], [0, 1.5], [0, 1.5]]}

#include "core/Dictionary.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace sluice::models {

class WallMotion {
public:
    enum class Type { constant, sinusoid, table };

    /// The motion of a region of system/particleDict (its `motion:`, or its constant
    /// `velocity:`), for a case of `dimensions`; bad input is an InputError at its line.
    static WallMotion fromRegion(const core::Dictionary& region, int dimensions) {
        WallMotion m;
        m.velocity_ = region.getVectorOr("velocity", dimensions, Eigen::Vector3d::Zero());
        if (!region.has("motion")) {
            return m;
        }
        const auto d = region.subDict("motion");
        const auto type = d.getChoice("type", {"constant", "sinusoid", "table"});
        if (type == "constant") {
            d.warnUnknownKeys({"type", "velocity"});
            m.velocity_ = d.getVectorOr("velocity", dimensions, m.velocity_);
        } else if (type == "sinusoid") {
            d.warnUnknownKeys({"type", "amplitude", "frequency", "phase"});
            m.type_ = Type::sinusoid;
            m.amplitude_ = d.getVector("amplitude", dimensions);
            m.omega_ =
                2.0 * std::numbers::pi * d.get<double>("frequency", core::positive<double>());
            m.phase_ = d.getOr<double>("phase", 0.0);
        } else {
            d.warnUnknownKeys({"type", "times", "velocities"});
            m.type_ = Type::table;
            for (const auto& t : d.getStringList("times")) {
                try {
                    m.times_.push_back(std::stod(t));
                } catch (const std::exception&) {
                    d.fail("times", "a list of numbers [s]");
                }
            }
            m.velocities_ = d.getVectorList("velocities", dimensions);
            if (m.times_.empty() || m.times_.size() != m.velocities_.size()) {
                d.failWith("velocities", "expected one velocity per time (" +
                                             std::to_string(m.times_.size()) + " times), found " +
                                             std::to_string(m.velocities_.size()));
            }
            if (!std::is_sorted(m.times_.begin(), m.times_.end()) ||
                std::adjacent_find(m.times_.begin(), m.times_.end()) != m.times_.end()) {
                d.failWith("times", "expected increasing times");
            }
        }
        return m;
    }

    Type type() const { return type_; }

    /// v(t) [m/s].
    Eigen::Vector3d velocity(double t) const {
        switch (type_) {
        case Type::sinusoid:
            return amplitude_ * (omega_ * std::cos(omega_ * t + phase_));
        case Type::table: {
            const auto [i, f] = segment(t);
            return (1.0 - f) * velocities_[i] + f * velocities_[std::min(i + 1, last())];
        }
        default:
            return velocity_;
        }
    }

    /// dv/dt (t) [m/s^2] (a table's: the slope of its segment; 0 outside it).
    Eigen::Vector3d acceleration(double t) const {
        switch (type_) {
        case Type::sinusoid:
            return amplitude_ * (-omega_ * omega_ * std::sin(omega_ * t + phase_));
        case Type::table: {
            if (t < times_.front() || t >= times_.back()) {
                return Eigen::Vector3d::Zero();
            }
            const auto i = segment(t).first;
            return (velocities_[i + 1] - velocities_[i]) / (times_[i + 1] - times_[i]);
        }
        default:
            return Eigen::Vector3d::Zero();
        }
    }

    /// x(t1) - x(t0) [m], exactly.
    Eigen::Vector3d displacement(double t0, double t1) const {
        switch (type_) {
        case Type::sinusoid:
            return amplitude_ * (std::sin(omega_ * t1 + phase_) - std::sin(omega_ * t0 + phase_));
        case Type::table:
            return position(t1) - position(t0);
        default:
            return (t1 - t0) * velocity_;
        }
    }

private:
    std::size_t last() const { return times_.size() - 1; }

    /// The segment i of t and the fraction f of the way from times_[i] to times_[i + 1].
    std::pair<std::size_t, double> segment(double t) const {
        if (t <= times_.front()) {
            return {0, 0.0};
        }
        if (t >= times_.back()) {
            return {last(), 0.0};
        }
        const auto i = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) -
                                                times_.begin() - 1);
        return {i, (t - times_[i]) / (times_[i + 1] - times_[i])};
    }

    /// The integral of the table's v from times_.front() to t.
    Eigen::Vector3d position(double t) const {
        Eigen::Vector3d x = Eigen::Vector3d::Zero();
        if (t <= times_.front()) {
            return (t - times_.front()) * velocities_.front();
        }
        for (std::size_t i = 0; i + 1 < times_.size() && times_[i] < t; ++i) {
            const double end = std::min(t, times_[i + 1]);
            const double span = end - times_[i];
            const Eigen::Vector3d vEnd = velocity(end);
            x += 0.5 * span * (velocities_[i] + vEnd);
        }
        if (t > times_.back()) {
            x += (t - times_.back()) * velocities_.back();
        }
        return x;
    }

    Type type_ = Type::constant;
    Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d amplitude_ = Eigen::Vector3d::Zero();
    double omega_ = 0.0;
    double phase_ = 0.0;
    std::vector<double> times_;
    std::vector<Eigen::Vector3d> velocities_;
};

} // namespace sluice::models
