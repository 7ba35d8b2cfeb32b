// SPDX-License-Identifier: Apache-2.0
#pragma once
// freeSurfaceGauge: the water-surface elevation along vertical lines (a wave gauge), "up"
// being against gravity. Along the line through each given point the fluid's kernel-sum colour
//
//   C(x) = sum_f V_f W(|x - x_f|),    V_f = m_f / rho_f,
//
// is 1 inside the fluid and about 1/2 on its surface; the gauge reads the highest point of the
// line where C = 1/2 (sampled every dx/10 from above, then refined by bisection), as the
// coordinate along "up" (the height, for gravity along -y or -z). A line with no fluid near
// writes nan. One file, elevation.dat, a column per gauge.
//
// Example specification (system/sphDict):
//   functions:
//     gauges:
//       type: freeSurfaceGauge
//       points: [[0.5, 0], [1.5, 0]]   # any point of each vertical line
//       writeInterval: 0.01

#include "postprocessing/FunctionObject.hpp"

#include <cmath>
#include <limits>

namespace sluice::postprocessing {

template <int Dim>
class FreeSurfaceGauge final : public FunctionObject<Dim> {
public:
    static constexpr const char* name = "freeSurfaceGauge";
    using Vec = Eigen::Matrix<double, Dim, 1>;

    explicit FreeSurfaceGauge(const Setup<Dim>& s)
        : points_(readPoints<Dim>(s.dict, "points")) {
        s.dict.warnUnknownKeys({"type", "writeInterval", "points"});
        if (s.physics.gravity.norm() == 0.0) {
            s.dict.failWith("type", "freeSurfaceGauge measures along gravity, and "
                                    "constant/fluidProperties has gravity zero");
        }
        up_ = -s.physics.gravity.normalized();
    }

    std::vector<Quantity> quantities() const override {
        Quantity q{"elevation", {}, {}};
        for (std::size_t p = 0; p < points_.size(); ++p) {
            q.header.push_back("Gauge " + std::to_string(p) + " through " +
                               describePoint<Dim>(points_[p]) + ", up " + describePoint<Dim>(up_));
            q.columns.push_back(std::to_string(p));
        }
        return {q};
    }

    std::vector<std::vector<double>> evaluate(const FieldContext<Dim>& c) const override {
        std::vector<double> row;
        const double radius = c.physics.supportRadius;
        for (const auto& p : points_) {
            // The fluid particles within the support of the line, and their span along it.
            double top = -std::numeric_limits<double>::infinity(), bottom = -top;
            for (std::size_t f = 0; f < c.set.size(); ++f) {
                if (c.set.kindOf(f) != particles::Kind::fluid) {
                    continue;
                }
                const Vec r = c.search.separation(c.set.position[f], p);
                const double along = r.dot(up_);
                if ((r - along * up_).norm() < radius) {
                    top = std::max(top, along);
                    bottom = std::min(bottom, along);
                }
            }
            if (top < bottom) {
                row.push_back(std::numeric_limits<double>::quiet_NaN());
                continue;
            }
            const auto colour = [&](double s) {
                const Vec x = p + s * up_;
                double sum = 0.0;
                c.search.forEachNeighbourOf(x, c.set.position, [&](std::size_t f) {
                    if (c.set.kindOf(f) == particles::Kind::fluid) {
                        sum += c.set.mass[f] / c.set.density[f] *
                               c.physics.W(c.search.separation(x, c.set.position[f]).norm());
                    }
                });
                return sum;
            };
            const double step = 0.1 * c.physics.dx;
            double s = top + radius;
            while (s > bottom - radius && colour(s) < 0.5) {
                s -= step;
            }
            if (s <= bottom - radius) {
                row.push_back(std::numeric_limits<double>::quiet_NaN());
                continue;
            }
            double lo = s, hi = s + step; // colour(lo) >= 1/2 > colour(hi)
            for (int k = 0; k < 30; ++k) {
                const double mid = 0.5 * (lo + hi);
                (colour(mid) >= 0.5 ? lo : hi) = mid;
            }
            row.push_back((p + 0.5 * (lo + hi) * up_).dot(up_));
        }
        return {row};
    }

private:
    std::vector<Vec> points_;
    Vec up_;
};

} // namespace sluice::postprocessing
