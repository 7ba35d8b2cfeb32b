#pragma once
// forces: the force the fluid exerts on the wall particles of a region of
// system/particleDict (named as there), split into its pressure and viscous parts. Each is
// the opposite of the force the region's wall particles w exert on the fluid particles a in
// the momentum equation (Eq. 3-11), summed over the pairs:
//
//   F_pressure = sum_w sum_a m_a m_w (p_a / rho_a^2 + p_w / rho_w^2) grad_a W_aw
//   F_viscous  = -sum_w sum_a m_a viscosity.pair(m_w, rho_a, rho_w, r_aw, v_a - v_w, grad_a W_aw)
//
// with the gauge pressures, the viscosity model of system/sphDict (Morris 3-19 or Cleary
// 3-20), and for v_w Adami's no-slip mirror 2 u_w - sum_f W_wf v_f / sum_f W_wf. In 2D the
// forces are per unit depth [N/m]. One file, force.dat: total, pressure and viscous, three
// columns each (z = 0 in 2D).
//
// Example specification (system/sphDict):
//   functions:
//     floor:
//       type: forces
//       region: tank            # a region of system/particleDict
//       writeInterval: 0.01

#include "models/viscosity/ViscosityModels.hpp"
#include "postprocessing/FunctionObject.hpp"

namespace sluice::postprocessing {

template <int Dim>
class Forces final : public FunctionObject<Dim> {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;

    explicit Forces(const Setup<Dim>& s) {
        s.dict.warnUnknownKeys({"type", "writeInterval", "region"});
        const auto name = s.dict.template get<std::string>("region");
        std::string names;
        for (const auto& r : s.regions) {
            names += (names.empty() ? "" : ", ") + r.name;
            if (r.name == name) {
                region_ = r;
            }
        }
        if (region_.name.empty()) {
            s.dict.failWith("region", "unknown region '" + name + "'; the particles' regions: " +
                                          (names.empty() ? "none recorded (regenerate the "
                                                           "particles with particleGen)"
                                                         : names));
        }
    }

    std::vector<Quantity> quantities() const override {
        Quantity q{
            "force", {"Force of the fluid on the wall particles of region " + region_.name}, {}};
        addVectorColumns(q.columns, "total");
        addVectorColumns(q.columns, "pressure");
        addVectorColumns(q.columns, "viscous");
        return {q};
    }

    std::vector<std::vector<double>> evaluate(const FieldContext<Dim>& c) const override {
        const auto& set = c.set;
        const auto& ph = c.physics;
        Vec pressure = Vec::Zero(), viscous = Vec::Zero();
        models::withViscosity(ph.viscosity, [&](const auto& viscosity) {
            for (std::size_t w = 0; w < set.size(); ++w) {
                if (set.kindOf(w) == particles::Kind::fluid || !region_.contains(set.id[w])) {
                    continue;
                }
                const Vec xw = set.position[w];
                double sumW = 0.0;
                Vec sumV = Vec::Zero();
                c.search.forEachNeighbourOf(xw, set.position, [&](std::size_t f) {
                    if (set.kindOf(f) == particles::Kind::fluid) {
                        const double wf = ph.W(c.search.separation(xw, set.position[f]).norm());
                        sumW += wf;
                        sumV += wf * set.velocity[f];
                    }
                });
                if (sumW == 0.0) {
                    continue;
                }
                const Vec vw = 2.0 * set.velocity[w] - sumV / sumW;
                const double rhow = set.density[w];
                const double pw = set.pressure[w] / (rhow * rhow);
                c.search.forEachNeighbourOf(xw, set.position, [&](std::size_t a) {
                    if (set.kindOf(a) != particles::Kind::fluid) {
                        return;
                    }
                    const Vec raw = c.search.separation(set.position[a], xw);
                    const double r2 = raw.squaredNorm();
                    const Vec gradW = ph.F(std::sqrt(r2)) * raw;
                    const double rhoa = set.density[a];
                    pressure +=
                        (set.mass[a] * set.mass[w] * (set.pressure[a] / (rhoa * rhoa) + pw)) *
                        gradW;
                    viscous -= set.mass[a] * viscosity.pair(set.mass[w], rhoa, rhow, raw, r2,
                                                            Vec(set.velocity[a] - vw), gradW);
                });
            }
        });
        std::vector<double> row;
        for (const Vec& v : {Vec(pressure + viscous), pressure, viscous}) {
            appendVector<Dim>(row, v);
        }
        return {row};
    }

private:
    io::RegionRange region_;
};

} // namespace sluice::postprocessing
