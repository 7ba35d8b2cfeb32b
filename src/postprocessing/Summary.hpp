// SPDX-License-Identifier: Apache-2.0
#pragma once
// summary: the run's bookkeeping over the fluid particles, one row per evaluation:
//   kineticEnergy  sum 1/2 m |v|^2 [J (2D: J/m)]
//   mass           sum m [kg (2D: kg/m)]
//   meanDensityError, maxDensityError   |rho / rho0 - 1| [-]
//   fluidParticles the count
//   removedMass    of the fluid particles removed for leaving the allowed region since t = 0
//                  (solvers/common/Outflow.hpp) [kg (2D: kg/m)]; mass + removedMass is the
//                  start's mass
//
// Example specification (system/sphDict):
//   functions:
//     run:
//       type: summary
//       writeInterval: 0.01

#include "postprocessing/FunctionObject.hpp"

#include <cmath>

namespace sluice::postprocessing {

template <int Dim>
class Summary final : public FunctionObject<Dim> {
public:
    static constexpr const char* name = "summary";
    explicit Summary(const Setup<Dim>& s) { s.dict.warnUnknownKeys({"type", "writeInterval"}); }

    bool needsSearch() const override { return false; }

    std::vector<Quantity> quantities() const override {
        return {{"summary",
                 {"Summary of the fluid particles"},
                 {"kineticEnergy", "mass", "meanDensityError", "maxDensityError", "fluidParticles",
                  "removedMass"}}};
    }

    std::vector<std::vector<double>> evaluate(const FieldContext<Dim>& c) const override {
        const auto& set = c.set;
        double energy = 0, mass = 0, errorSum = 0, errorMax = 0;
        long count = 0;
        for (std::size_t i = 0; i < set.size(); ++i) {
            if (set.kindOf(i) != particles::Kind::fluid) {
                continue;
            }
            energy += 0.5 * set.mass[i] * set.velocity[i].squaredNorm();
            mass += set.mass[i];
            const double e = std::abs(set.density[i] / c.physics.rho0 - 1.0);
            errorSum += e;
            errorMax = std::max(errorMax, e);
            ++count;
        }
        return {{energy, mass, count ? errorSum / static_cast<double>(count) : 0.0, errorMax,
                 static_cast<double>(count), c.removedMass}};
    }
};

} // namespace sluice::postprocessing
