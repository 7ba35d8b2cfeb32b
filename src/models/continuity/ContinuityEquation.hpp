// SPDX-License-Identifier: Apache-2.0
#pragma once
// Continuity equation, seed Eq. 3-10 (doc/theory.md §3.1):
//
//   d rho_a / dt = sum_b m_b (v_a - v_b) . grad_a W_ab                       [kg/(m^3 s)]
//
// m_b mass [kg], v velocity [m/s], grad_a W_ab [m^-(d+1)]. Wall particles enter with their own
// (prescribed) velocity, so a wall at rest stops the fluid's normal velocity.
//
// Example specification: none; WCSPH always integrates density by this equation.
//
// Reference: J.J. Monaghan (1992), Smoothed particle hydrodynamics, Annu. Rev. Astron.
// Astrophys. 30:543-574.

namespace sluice::models {

struct ContinuityEquation {
    /// One neighbour's contribution to d rho_a / dt, with vDotGradW = (v_a - v_b) . grad_a W_ab
    /// (a number, so that pair loops can run neighbours in vector lanes).
    static double pair(double mb, double vDotGradW) { return mb * vDotGradW; }
};

} // namespace sluice::models
