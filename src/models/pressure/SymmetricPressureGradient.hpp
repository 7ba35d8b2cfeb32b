// SPDX-License-Identifier: Apache-2.0
#pragma once
// Pressure acceleration, seed Eq. 3-13 (doc/theory.md §5.2), the symmetric form that conserves
// momentum exactly:
//
//   a^p_a = - s sum_b m_b ( P_a / rho_a^2 + P_b / rho_b^2 + R_ab f_ab^n ) grad_a W_ab    [m/s^2]
//
// P absolute pressure [Pa] (gauge pressure plus backgroundPressure), rho density [kg/m^3],
// R_ab f_ab^n Monaghan's tensile term (MonaghanTensileCorrection, zero by default), and s the
// lattice scale (doc/theory.md §5.4): with kernel.latticeCorrection (the default) s = 1 / M,
// M = kernels::latticeGradientMoment, so that the gradient of a linear pressure field is exact
// on the particles' initial lattice and a hydrostatic column carries its weight; s = 1 without.
// s is one number for every pair, so the pair terms stay antisymmetric.
//
// Example specification (system/sphDict; the form itself is part of every run):
//   kernel:
//     latticeCorrection: true     # s = 1 / M; false: s = 1
//
// Reference: J.J. Monaghan (1992), Smoothed particle hydrodynamics, Annu. Rev. Astron.
// Astrophys. 30:543-574.

#include "kernels/LatticeSum.hpp"

namespace sluice::models {

struct SymmetricPressureGradient {
    double latticeScale = 1.0; ///< s

    /// s = 1 / M of the kernel on the lattice of spacing dx, or 1 without the correction.
    template <int Dim, class Kernel>
    static SymmetricPressureGradient forLattice(const Kernel& W, double dx, bool correct) {
        return {correct ? 1.0 / kernels::latticeGradientMoment<Dim>(W, dx) : 1.0};
    }

    /// One neighbour's contribution to a^p_a, from P/rho^2 of both particles and the tensile term.
    template <class Vec>
    Vec pair(double mb, double pOverRho2a, double pOverRho2b, double tensile,
             const Vec& gradW) const {
        return -(mb * latticeScale) * (pOverRho2a + pOverRho2b + tensile) * gradW;
    }
};

} // namespace sluice::models
