// SPDX-License-Identifier: Apache-2.0
#pragma once
// forces: the force the fluid exerts on the wall particles of a region of
// system/particleDict (named as there), split into its pressure and viscous parts. Each is
// the opposite of the force the region's wall particles w exert on the fluid particles a in
// the momentum equation (Eq. 3-11), summed over the pairs,
//
//   F = -sum_w sum_a m_a a_(a <- w)
//
// with a_(a <- w) the solver's own pair term (Physics::pairAcceleration: for WCSPH
// wcsph::pairTerms, the term its acceleration loop sums, with the absolute pressure, the
// tensile term, the viscosity model and the wall velocity of the wall treatment in use). So the
// force is the one the solver applied, whatever the options. In 2D the forces are per unit
// depth [N/m]. One file, force.dat: total, pressure and viscous, three columns each (z = 0 in
// 2D).
//
// Example specification (system/sphDict):
//   functions:
//     floor:
//       type: forces
//       region: tank            # a region of system/particleDict
//       writeInterval: 0.01

#include "postprocessing/FunctionObject.hpp"

#include <algorithm>
#include <stdexcept>

namespace sluice::postprocessing {

template <int Dim>
class Forces final : public FunctionObject<Dim> {
public:
    static constexpr const char* name = "forces";
    using Vec = Eigen::Matrix<double, Dim, 1>;

    explicit Forces(const Setup<Dim>& s) {
        if (!s.physics.pairAcceleration) {
            throw std::logic_error(
                "forces needs the solver's pair term (Physics::pairAcceleration)");
        }
        s.dict.warnUnknownKeys({"type", "writeInterval", "region"});
        const auto regionName = s.dict.template get<std::string>("region");
        std::string names;
        for (const auto& r : s.regions) {
            names += (names.empty() ? "" : ", ") + r.name;
            if (r.name == regionName) {
                region_ = r;
            }
        }
        if (region_.name.empty()) {
            s.dict.failWith("region", "unknown region '" + regionName +
                                          "'; the particles' regions: " +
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

    /// A sum over the region's wall particles: a parallel rank adds its own walls' pairs.
    bool sumsOverParticles() const override { return true; }

    std::vector<std::vector<double>> evaluate(const FieldContext<Dim>& c) const override {
        const auto& set = c.set;
        const auto& ph = c.physics;
        Vec pressure = Vec::Zero(), viscous = Vec::Zero();
        const std::size_t walls = std::min(c.owned, set.size());
        for (std::size_t w = 0; w < walls; ++w) {
            if (set.kindOf(w) == particles::Kind::fluid || !region_.contains(set.id[w])) {
                continue;
            }
            c.search.forEachNeighbourOf(set.position[w], set.position, [&](std::size_t a) {
                if (set.kindOf(a) == particles::Kind::fluid) {
                    const auto t = ph.pairAcceleration(a, w);
                    pressure -= set.mass[a] * t.pressure;
                    viscous -= set.mass[a] * t.viscous;
                }
            });
        }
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
