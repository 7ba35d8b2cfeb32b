// SPDX-License-Identifier: Apache-2.0
#pragma once
// wallPressure: pressure sensors on a wall, as an experiment's transducers measure it: the
// pressure the fluid exerts on the wall surface, averaged over the sensor's face.
//
// At a point x on the wall surface the pressure is taken as Adami et al. (2012) extrapolate
// it to a wall particle, from the fluid particles f within the kernel support:
//
//   p(x) = [ sum_f p_f W_xf + g . sum_f rho_f (x - x_f) W_xf ] / sum_f W_xf,
//
// which carries the hydrostatic part across the gap between the fluid and the surface (a plain
// kernel average would read the pressure 0.4 h inside the fluid). The sensor value is the mean
// of p over points on the sensor face: a segment of half-width `radius` along the wall in 2D,
// a disk of that radius in 3D (centre and 8 points on each of two rings), the face normal to
// `normal` (pointing into the fluid). A sensor with no fluid near writes nan.
//
// Example specification (system/sphDict):
//   functions:
//     wallSensors:
//       type: wallPressure
//       points: [[4.0, 0.16]]     # sensor centres on the wall surface
//       normal: [-1, 0]           # into the fluid
//       radius: 0.0045            # sensor radius [m]; default dx
//       writeInterval: 0.0005

#include "core/Log.hpp"
#include "models/boundary/AdamiWall.hpp"
#include "postprocessing/FunctionObject.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <numbers>

namespace sluice::postprocessing {

template <int Dim>
class WallPressure final : public FunctionObject<Dim> {
public:
    static constexpr const char* name = "wallPressure";
    using Vec = Eigen::Matrix<double, Dim, 1>;

    explicit WallPressure(const Setup<Dim>& s)
        : points_(readPoints<Dim>(s.dict, "points")) {
        s.dict.warnUnknownKeys({"type", "writeInterval", "points", "normal", "radius"});
        const Vec normal = s.dict.getVector("normal", Dim).template head<Dim>();
        if (normal.norm() == 0.0) {
            s.dict.fail("normal", "a vector that is not zero");
        }
        const double radius =
            s.dict.template getOr<double>("radius", s.physics.dx, core::positive<double>());
        // Sample offsets on the sensor face.
        if (std::abs(normal.norm() - 1.0) > 1e-6) {
            core::warning(s.dict.file() + ":" + std::to_string(s.dict.line("normal")) + ": key '" +
                          s.dict.keyPath("normal") + "': " + s.dict.found("normal") +
                          " is not a unit vector (length " + core::formatNumber(normal.norm()) +
                          "); the sensor uses its direction");
        }
        const Vec n = normal.normalized();
        offsets_.push_back(Vec::Zero());
        if constexpr (Dim == 2) {
            const Vec t(-n.y(), n.x());
            for (const double f : {-1.0, -0.5, 0.5, 1.0}) {
                offsets_.push_back(f * radius * t);
            }
        } else {
            const Vec helper = std::abs(n.x()) < 0.9 ? Vec::UnitX() : Vec::UnitY();
            const Vec t1 = n.cross(helper).normalized(), t2 = n.cross(t1);
            for (const double ring : {0.5, 1.0}) {
                for (int k = 0; k < 8; ++k) {
                    const double a = k * std::numbers::pi / 4;
                    offsets_.push_back(ring * radius * (std::cos(a) * t1 + std::sin(a) * t2));
                }
            }
        }
    }

    std::vector<Quantity> quantities() const override {
        Quantity q{"pressure", {}, {}};
        for (std::size_t p = 0; p < points_.size(); ++p) {
            q.header.push_back("Sensor " + std::to_string(p) + " " +
                               describePoint<Dim>(points_[p]));
            q.columns.push_back(std::to_string(p));
        }
        return {q};
    }

    std::vector<std::vector<double>> evaluate(const FieldContext<Dim>& c) const override {
        std::vector<double> row;
        for (const auto& centre : points_) {
            double sum = 0.0;
            int samples = 0;
            for (const auto& offset : offsets_) {
                const Vec x = centre + offset;
                double sumW = 0.0, sumP = 0.0;
                Vec sumRhoR = Vec::Zero();
                c.search.forEachNeighbourOf(x, c.set.position, [&](std::size_t f) {
                    if (c.set.kindOf(f) != particles::Kind::fluid) {
                        return;
                    }
                    const Vec r = c.search.separation(x, c.set.position[f]);
                    const double w = c.physics.W(r.norm());
                    sumW += w;
                    sumP += w * c.set.pressure[f];
                    sumRhoR += (w * c.set.density[f]) * r;
                });
                if (sumW > 0.0) {
                    sum += models::adamiPressure(sumP, c.physics.gravity.dot(sumRhoR), sumW);
                    ++samples;
                }
            }
            row.push_back(samples ? sum / samples : std::numeric_limits<double>::quiet_NaN());
        }
        return {row};
    }

private:
    std::vector<Vec> points_;
    std::vector<Vec> offsets_;
};

} // namespace sluice::postprocessing
