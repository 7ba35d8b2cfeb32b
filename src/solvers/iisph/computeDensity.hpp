// SPDX-License-Identifier: Apache-2.0
#pragma once
// IISPH procedure "predict advection", first line (Ihmsen et al. 2014, Algorithm 2, step 1;
// doc/theory.md §10.1): the density by summation, the particle's own contribution and the walls
// included,
//
//   rho_i = (1 / sigma) sum_b m_b W_ib                                               [kg/m^3]
//
// (IISPH sums the density instead of integrating Eq. 3-10). sigma = dx^d sum_lattice W is the
// kernel sum of a full lattice of spacing dx (1.0105 for Wendland C2 at h/dx = 1.3 in 2D): with
// it, fluid at rest on the lattice has rho = rho0 exactly and the particle volume m / rho is
// dx^d, as for WCSPH. Without it the pressure solve pushes against the kernel's
// partition-of-unity error every step; rescaling the masses instead (m = rho0 / sum_lattice W)
// weakens the pressure force by sigma, and a resting tank's pressure came out 2 to 3 % over
// rho0 g (H - y). Every density sum of the solver (predictAdvection, pressureSolve) carries
// the same 1 / sigma.

#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"

namespace sluice::iisph {

template <int Dim, class Kernel>
void computeDensity(particles::ParticleSet<Dim>& set, const particles::NeighbourSearch<Dim>& search,
                    const Kernel& W, double sigma) {
    const auto n = static_cast<std::ptrdiff_t>(set.size());
    const double self = W.W(0.0);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (set.kindOf(i) != particles::Kind::fluid) {
            continue;
        }
        double rho = set.mass[i] * self;
        for (const auto b : search.neighbours(i)) {
            rho += set.mass[b] * W.W(search.separation(set.position[i], set.position[b]).norm());
        }
        set.density[i] = rho / sigma;
    }
}

} // namespace sluice::iisph
