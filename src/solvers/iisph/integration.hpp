// SPDX-License-Identifier: Apache-2.0
#pragma once
// IISPH procedure "integration" (Ihmsen et al. 2014, Algorithm 2; doc/theory.md §10.5, step 9):
// with the pressures of the solve,
//
//   v_i = v*_i + dt a^p_i,    x_i += dt v_i
//
// (symplectic Euler, as the paper), in two parts so that an implicit viscous step (Eq. 3-22) can
// come between them: updateVelocity, then the drift of integration/Leapfrog.hpp. Moving walls
// drift with their own velocity.

#include "integration/Leapfrog.hpp"
#include "solvers/iisph/IisphFields.hpp"
#include "solvers/iisph/extrapolateWallPressure.hpp"
#include "solvers/iisph/pressureAcceleration.hpp"

namespace sluice::iisph {

template <int Dim>
void updateVelocity(particles::ParticleSet<Dim>& set, const particles::NeighbourSearch<Dim>& search,
                    const PairKernels<Dim>& k, const WallExtrapolation& walls, double dt,
                    IisphFields<Dim>& f, const RankExchange<Dim>& ranks = {}) {
    // The pressures of the last sweep (the sweep's own a^p was that of the one before).
    extrapolateWallPressure(set, search, k, walls, set.pressure);
    ranks.refresh(set.pressure);
    pressureAcceleration(set, search, k, set.pressure, f);
    ranks.refresh(f.pressureAcceleration);
    const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (set.kindOf(i) == particles::Kind::fluid) {
            set.velocity[i] = f.advectedVelocity[i] + dt * f.pressureAcceleration[i];
        }
    }
}

} // namespace sluice::iisph
