// SPDX-License-Identifier: Apache-2.0
#pragma once
// Pressure acceleration, seed Eq. 3-13 (doc/theory.md §5.2), the symmetric form that conserves
// momentum exactly:
//
//   a^p_a = - sum_b m_b ( P_a / rho_a^2 + P_b / rho_b^2 + R_ab f_ab^n ) grad_a W_ab      [m/s^2]
//
// P absolute pressure [Pa] (gauge pressure plus backgroundPressure), rho density [kg/m^3],
// R_ab f_ab^n Monaghan's tensile term (MonaghanTensileCorrection, zero by default).
//
// Example specification: none; it is part of every WCSPH run.
//
// Reference: J.J. Monaghan (1992), Smoothed particle hydrodynamics, Annu. Rev. Astron.
// Astrophys. 30:543-574.

namespace sluice::models {

struct SymmetricPressureGradient {
    /// One neighbour's contribution to a^p_a, from P/rho^2 of both particles and the tensile term.
    template <class Vec>
    static Vec pair(double mb, double pOverRho2a, double pOverRho2b, double tensile,
                    const Vec& gradW) {
        return -mb * (pOverRho2a + pOverRho2b + tensile) * gradW;
    }
};

} // namespace sluice::models
