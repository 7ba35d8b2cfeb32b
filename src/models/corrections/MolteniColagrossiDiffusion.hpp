// SPDX-License-Identifier: Apache-2.0
#pragma once
// Density diffusion of Molteni & Colagrossi (2009), the delta-SPH term added to Eq. 3-10:
//
//   D_a = delta h c0 sum_b 2 (rho_a - rho_b) (r_ab . grad_a W_ab) / (r_ab^2 + eta^2) m_b / rho_b
//                                                                           [kg/(m^3 s)]
//
// a Laplacian of density times delta h c0, which damps the high-frequency pressure noise of
// weakly compressible SPH. delta [-] (0.1 usual), h smoothing length [m], c0 sound speed [m/s].
// Fluid neighbours only. Under gravity it also diffuses the hydrostatic density gradient, which
// slowly pulls a resting column out of balance; FourtakasDiffusion removes that part.
//
// Example specification (system/sphDict):
//   densityDiffusion:
//     model: molteniColagrossi
//     delta: 0.1
//
// Reference: D. Molteni, A. Colagrossi (2009), A simple procedure to improve the pressure
// evaluation in hydrodynamic context using the SPH, Comput. Phys. Commun. 180:861-872.

namespace sluice::models {

struct MolteniColagrossiDiffusion {
    static constexpr const char* name = "molteniColagrossi";
    /// The density difference that diffuses (gDotR = g . r_ab).
    static double difference(double rhoa, double rhob, double /*gDotR*/, double /*rho0OverC02*/) {
        return rhoa - rhob;
    }
};

} // namespace sluice::models
