#pragma once
// IISPH procedure "integration" (Ihmsen et al. 2014, Algorithm 2; formulation §5 step 9): with
// the pressures of the solve,
//
//   v_i = v*_i + dt a^p_i,    x_i += dt v_i
//
// (symplectic Euler, as the paper). Moving walls drift with their own velocity.

#include "integration/Leapfrog.hpp"
#include "solvers/iisph/IisphFields.hpp"
#include "solvers/iisph/extrapolateWallPressure.hpp"
#include "solvers/iisph/pressureAcceleration.hpp"

#include <optional>

namespace sluice::iisph {

template <int Dim>
void integration(particles::ParticleSet<Dim>& set, const particles::NeighbourSearch<Dim>& search,
                 const PairKernels<Dim>& k, const WallExtrapolation& walls, double dt,
                 IisphFields<Dim>& f, const std::optional<particles::PeriodicDomain<Dim>>& domain) {
    // The pressures of the last sweep (the sweep's own a^p was that of the one before).
    extrapolateWallPressure(set, search, k, walls, set.pressure);
    pressureAcceleration(set, search, k, set.pressure, f.pressureAcceleration);
    const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (set.kindOf(i) == particles::Kind::fluid) {
            set.velocity[i] = f.advectedVelocity[i] + dt * f.pressureAcceleration[i];
        }
    }
    sluice::integration::drift(set, dt, domain);
}

} // namespace sluice::iisph
