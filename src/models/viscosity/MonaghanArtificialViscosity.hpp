// SPDX-License-Identifier: Apache-2.0
#pragma once
// Artificial viscosity of Monaghan (1992), the form DualSPHysics users know
// (doc/theory.md §6.4, Eqs. 6.6-6.8):
//
//   a^v_a = -sum_b m_b Pi_ab grad_a W_ab                                               [m/s^2]
//   Pi_ab = -alpha c0 mu_ab / rhobar_ab   when v_ab . r_ab < 0 (approaching pairs), else 0
//   mu_ab = h v_ab . r_ab / (r_ab^2 + eta^2),   eta^2 = 0.01 h^2,   rhobar_ab = (rho_a + rho_b) / 2
//
// alpha [-], c0 the case's sound speed, h the smoothing length. A numerical viscosity: it does
// not use the viscosity of constant/fluidProperties; its effective kinematic viscosity is about
// alpha h c0 / (2 (d + 2)) (Monaghan 2005). It switches on the sign of v_ab . r_ab, so it is
// not linear in the velocities and cannot be solved implicitly (solution: implicit is refused).
// Its stability enters the acoustic time-step criterion through the viscous rate
// max |v_ab . r_ab| / (r_ab^2 + eta^2); it adds no explicit-viscous limit of its own.
//
// Example specification (system/sphDict):
//   viscosity:
//     model: artificial
//     alpha: 0.01               # default 0.01
//
// References: J.J. Monaghan (1992), Smoothed particle hydrodynamics, Annu. Rev. Astron.
// Astrophys. 30:543-574; J.J. Monaghan (2005), Smoothed particle hydrodynamics, Rep. Prog.
// Phys. 68:1703-1759.

#include "core/Dictionary.hpp"
#include "core/Strings.hpp"
#include "models/viscosity/ViscosityContext.hpp"

#include <limits>
#include <string>
#include <vector>

namespace sluice::models {

class MonaghanArtificialViscosity {
public:
    static constexpr const char* name = "artificial";
    static constexpr bool linear = false; ///< the switch on v_ab . r_ab
    static std::vector<std::string> keys() { return {"alpha"}; }

    template <int Dim, class Kernel>
    static MonaghanArtificialViscosity fromDict(const core::Dictionary& d,
                                                const ViscosityContext& c, const Kernel&) {
        return MonaghanArtificialViscosity(
            d.getOr<double>("alpha", 0.01, core::nonNegative<double>()), c.soundSpeed, c.h);
    }

    /// @param alpha [-]; @param c0 sound speed [m/s]; @param h smoothing length [m]
    MonaghanArtificialViscosity(double alpha, double c0, double h)
        : alpha_(alpha)
        , alphaC0H_(alpha * c0 * h)
        , eta2_(0.01 * h * h) {}

    template <class Vec>
    Vec pair(double mb, double rhoa, double rhob, const Vec& rab, double r2, const Vec& vab,
             const Vec& gradW) const {
        const double vr = vab.dot(rab);
        if (vr >= 0.0) {
            return Vec::Zero();
        }
        // -m_b Pi_ab grad W with Pi_ab = -alpha c0 h vr / ((r2 + eta2) rhobar)
        return (mb * alphaC0H_ * vr / ((r2 + eta2_) * 0.5 * (rhoa + rhob))) * gradW;
    }

    double explicitStepLimit(double /*h*/) const { return std::numeric_limits<double>::max(); }

    std::string describe() const {
        return std::string(name) + " (alpha = " + core::formatNumber(alpha_) +
               ", nu ~ alpha h c0 / (2 (d + 2)))";
    }

private:
    double alpha_;
    double alphaC0H_; ///< alpha c0 h [m^2/s]
    double eta2_;     ///< 0.01 h^2 [m^2]
};

} // namespace sluice::models
