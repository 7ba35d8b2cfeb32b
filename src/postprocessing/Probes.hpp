// SPDX-License-Identifier: Apache-2.0
#pragma once
// probes: pressure, velocity and density at fixed points, interpolated from the fluid particles
// within the kernel support by the Shepard-corrected kernel sum
//
//   f(x) = sum_b V_b f_b W(|x - x_b|) / sum_b V_b W(|x - x_b|),    V_b = m_b / rho_b,
//
// which keeps a constant exact where the support is cut (at a wall or the free surface). A
// point with no fluid particle within the support writes nan. One file per field:
// pressure.dat (one column per point), velocity.dat (three per point, z = 0 in 2D),
// density.dat.
//
// Example specification (system/sphDict):
//   functions:
//     sensors:
//       type: probes
//       fields: [pressure, velocity]      # default: pressure, velocity, density
//       points: [[0.2, 0.1], [0.3, 0.1]]
//       writeInterval: 0.001              # default: every step

#include "postprocessing/FunctionObject.hpp"

#include <limits>

namespace sluice::postprocessing {

template <int Dim>
class Probes final : public FunctionObject<Dim> {
public:
    static constexpr const char* name = "probes";
    using Vec = Eigen::Matrix<double, Dim, 1>;

    explicit Probes(const Setup<Dim>& s)
        : points_(readPoints<Dim>(s.dict, "points")) {
        s.dict.warnUnknownKeys({"type", "writeInterval", "fields", "points"});
        fields_ = s.dict.getStringListOr("fields", {"pressure", "velocity", "density"});
        for (const auto& f : fields_) {
            if (f != "pressure" && f != "velocity" && f != "density") {
                s.dict.failWith("fields", "unknown field '" + f +
                                              "'; probes can sample: pressure, velocity, density");
            }
        }
    }

    std::vector<Quantity> quantities() const override {
        std::vector<Quantity> q;
        for (const auto& f : fields_) {
            Quantity quantity{f, {}, {}};
            for (std::size_t p = 0; p < points_.size(); ++p) {
                quantity.header.push_back("Probe " + std::to_string(p) + " " +
                                          describePoint<Dim>(points_[p]));
                if (f == "velocity") {
                    addVectorColumns(quantity.columns, std::to_string(p));
                } else {
                    quantity.columns.push_back(std::to_string(p));
                }
            }
            q.push_back(std::move(quantity));
        }
        return q;
    }

    std::vector<std::vector<double>> evaluate(const FieldContext<Dim>& c) const override {
        std::vector<std::vector<double>> rows(fields_.size());
        for (const auto& point : points_) {
            double sumW = 0, p = 0, rho = 0;
            Vec v = Vec::Zero();
            c.search.forEachNeighbourOf(point, c.set.position, [&](std::size_t b) {
                if (c.set.kindOf(b) != particles::Kind::fluid) {
                    return;
                }
                const double w = c.set.mass[b] / c.set.density[b] *
                                 c.physics.W(c.search.separation(point, c.set.position[b]).norm());
                sumW += w;
                p += w * c.set.pressure[b];
                rho += w * c.set.density[b];
                v += w * c.set.velocity[b];
            });
            const double nan = std::numeric_limits<double>::quiet_NaN();
            for (std::size_t f = 0; f < fields_.size(); ++f) {
                if (fields_[f] == "velocity") {
                    appendVector<Dim>(rows[f], sumW > 0 ? Vec(v / sumW) : Vec::Constant(nan));
                } else {
                    rows[f].push_back(sumW > 0 ? (fields_[f] == "pressure" ? p : rho) / sumW : nan);
                }
            }
        }
        return rows;
    }

private:
    std::vector<Vec> points_;
    std::vector<std::string> fields_;
};

} // namespace sluice::postprocessing
