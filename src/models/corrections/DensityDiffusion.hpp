// SPDX-License-Identifier: Apache-2.0
#pragma once
// The density-diffusion catalogue and the delta-SPH term they share (doc/theory.md §3), added
// to the continuity equation 3-10 for fluid pairs:
//
//   d rho_a/dt += 2 delta h c0 sum_{b fluid} D_ab (r_ab . grad_a W_ab) / (r_ab^2 + eta^2) m_b /
//   rho_b
//
// D_ab the model's density difference (Model::difference): rho_a - rho_b for Molteni &
// Colagrossi, with the hydrostatic part taken out for Fourtakas et al. delta = densityDiffusion
// .delta, eta^2 = viscosity.minimumDistanceFactor dx^2. Adding a model is its file (a name and
// difference()) plus one entry in DiffusionCatalogue.
//
// Example specification (system/sphDict):
//   densityDiffusion:
//     model: fourtakas      # fourtakas | molteniColagrossi | none
//     delta: 0.1

#include "core/Catalogue.hpp"
#include "models/corrections/FourtakasDiffusion.hpp"
#include "models/corrections/MolteniColagrossiDiffusion.hpp"
#include "models/corrections/NoDiffusion.hpp"

namespace sluice::models {

using DiffusionCatalogue =
    core::Catalogue<FourtakasDiffusion, MolteniColagrossiDiffusion, NoDiffusion>;

/// What the delta-SPH term needs of the case.
struct DiffusionParameters {
    double scale;       ///< 2 delta h c0 [m^2/s]
    double eta2;        ///< eta^2 [m^2]
    double rho0OverC02; ///< rho0 / c0^2 [kg s^2/m^5]
};

/// The term's share of fluid neighbour b in d rho_a / dt [kg/(m^3 s)]; a pair loop skips the
/// call for NoDiffusion (if constexpr), so that model costs nothing there.
/// rDotGradW = r_ab . grad_a W_ab, gDotR = g . r_ab.
template <class Model>
double densityDiffusion(const DiffusionParameters& p, double rhoa, double rhob, double mb,
                        double r2, double rDotGradW, double gDotR) {
    const double d = Model::difference(rhoa, rhob, gDotR, p.rho0OverC02);
    // One division per pair: the pair loops wait on the divider (bench/README.md).
    return p.scale * d * rDotGradW * mb / ((r2 + p.eta2) * rhob);
}

} // namespace sluice::models
