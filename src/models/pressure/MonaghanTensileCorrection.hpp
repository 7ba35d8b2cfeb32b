// SPDX-License-Identifier: Apache-2.0
#pragma once
// Monaghan's (2000) artificial pressure against the tensile instability, seed Eq. 3-13..3-18
// (doc/theory.md §5.3). It adds R_ab f_ab^n to the pressure term of Eq. 3-13:
//
//   f_ab = W(r_ab) / W(dx)                                   (3-14)
//   R_ab = R_a + R_b                                         (3-16)
//   R_a  = eps_a |P_a| / rho_a^2,  eps_a = K_neg if P_a < 0, K_pos if P_a > 0, 0 if P_a = 0
//                                                            (3-17, 3-18)       [Pa m^3/kg^2]
//
// n = stabilityDegree, K_pos = stabilityPositiveFactor, K_neg = stabilityNegativeFactor; both
// factors 0 (the default) switch the correction off. Used by WCSPH only. P is the absolute
// pressure, background pressure included.
//
// Example specification (system/sphDict):
//   tensileCorrection:
//     stabilityDegree: 4
//     stabilityPositiveFactor: 0.01
//     stabilityNegativeFactor: 0.2
//
// Reference: J.J. Monaghan (2000), SPH without a tensile instability, J. Comput. Phys.
// 159:290-311.

#include <cmath>

namespace sluice::models {

class MonaghanTensileCorrection {
public:
    /// @param wAtDx  W(dx) of the kernel in use [m^-d]
    MonaghanTensileCorrection(double stabilityDegree, double positiveFactor, double negativeFactor,
                              double wAtDx)
        : n_(stabilityDegree)
        , kPos_(positiveFactor)
        , kNeg_(negativeFactor)
        , invWdx_(1.0 / wAtDx)
        , integerDegree_(std::floor(stabilityDegree) == stabilityDegree && stabilityDegree <= 8) {}

    bool enabled() const { return kPos_ > 0.0 || kNeg_ > 0.0; }

    /// R_a of Eq. 3-17 from the absolute pressure and density of one particle.
    double coefficient(double P, double rho) const {
        const double eps = P < 0.0 ? kNeg_ : (P > 0.0 ? kPos_ : 0.0);
        return eps * std::abs(P) / (rho * rho);
    }

    /// R_ab f_ab^n for a pair at kernel value W_ab.
    double pairTerm(double Ra, double Rb, double Wab) const {
        const double f = Wab * invWdx_;
        double fn = 1.0;
        if (integerDegree_) {
            for (int k = 0; k < static_cast<int>(n_); ++k) {
                fn *= f;
            }
        } else {
            fn = std::pow(f, n_);
        }
        return (Ra + Rb) * fn;
    }

private:
    double n_;
    double kPos_;
    double kNeg_;
    double invWdx_;
    bool integerDegree_;
};

} // namespace sluice::models
