// SPDX-License-Identifier: Apache-2.0
#pragma once
// Density diffusion of Fourtakas, Dominguez, Vacondio & Rogers (2019): the delta-SPH term of
// MolteniColagrossiDiffusion with the hydrostatic part of the density difference taken out,
//
//   D_a = delta h c0 sum_b 2 [(rho_a - rho_b) - (rho_a^H - rho_b^H)] (r_ab . grad_a W_ab)
//                          / (r_ab^2 + eta^2) m_b / rho_b                    [kg/(m^3 s)]
//   rho_a^H - rho_b^H = rho0 g . r_ab / c0^2
//
// so that a fluid at rest under gravity is left alone. The hydrostatic difference is the first
// order of Fourtakas' Tait form rho0 [(1 + rho0 g . r_ab / B)^(1/gamma) - 1]; they differ by
// O((g r_ab / c0^2)^2), below 1e-8 rho0 at h = 1 cm and c0 = 15 m/s. The project's default.
//
// Example specification (system/sphDict):
//   densityDiffusion:
//     model: fourtakas
//     delta: 0.1
//
// Reference: G. Fourtakas, J.M. Dominguez, R. Vacondio, B.D. Rogers (2019), Local uniform
// stencil (LUST) boundary condition for arbitrary 3-D boundaries in parallel smoothed particle
// hydrodynamics (SPH) models, Computers & Fluids 190:346-361.

namespace sluice::models {

struct FourtakasDiffusion {
    static constexpr const char* name = "fourtakas";
    /// The density difference that diffuses (gDotR = g . r_ab).
    static double difference(double rhoa, double rhob, double gDotR, double rho0OverC02) {
        return (rhoa - rhob) - rho0OverC02 * gDotR;
    }
};

} // namespace sluice::models
