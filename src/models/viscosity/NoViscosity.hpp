// SPDX-License-Identifier: Apache-2.0
#pragma once
// viscosity.model: none, for inviscid runs: no viscous acceleration and no explicit-viscous
// time-step limit.
//
// Example specification (system/sphDict):
//   viscosity:
//     model: none

#include "core/Dictionary.hpp"
#include "models/viscosity/ViscosityContext.hpp"

#include <limits>
#include <string>
#include <vector>

namespace sluice::models {

class NoViscosity {
public:
    static constexpr const char* name = "none";
    static constexpr bool linear = true; ///< (trivially) solvable implicitly
    static std::vector<std::string> keys() { return {}; }
    template <int Dim, class Kernel>
    static NoViscosity fromDict(const core::Dictionary&, const ViscosityContext&, const Kernel&) {
        return {};
    }

    template <class Vec>
    Vec pair(double, double, double, const Vec&, double, const Vec&, const Vec&) const {
        return Vec::Zero();
    }
    double coefficient(double, double, double, double, double) const { return 0.0; }
    template <class Vec>
    static Vec apply(double, const Vec&, const Vec&) {
        return Vec::Zero();
    }
    template <class Mat, class Vec>
    static Mat block(double, const Vec&) {
        return Mat::Zero();
    }
    double explicitStepLimit(double /*h*/) const { return std::numeric_limits<double>::max(); }
    std::string describe() const { return name; }
};

} // namespace sluice::models
