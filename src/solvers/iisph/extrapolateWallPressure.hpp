#pragma once
// Wall pressure for IISPH: each wall particle w takes the pressure Adami, Hu & Adams (2012)
// extrapolate from its fluid neighbours f (models/boundary/AdamiWall.hpp),
//
//   p_w = max(0, [sum_f p_f W_wf + g . sum_f rho_f r_wf W_wf] / sum_f W_wf)          [Pa]
//
// clamped at zero like the fluid (no suction at the free surface). Pressure mirroring
// (p_w = p_i, as Akinci et al. 2012) balances a uniform pressure but not its gradient along a
// wall: next to a side wall a resting tank's fluid saw half the hydrostatic gradient, slid
// down the wall and set the tank circulating at 1 m/s within 0.5 s, while the pressure solve
// converged (density is blind to shear). p_w is affine in the fluid pressures, so the Jacobi
// sweeps recompute it from the current iterate; the solution is that of the affine system.

#include "models/boundary/AdamiWall.hpp"

namespace sluice::iisph {

template <int Dim, class Kernel>
void extrapolateWallPressure(const particles::ParticleSet<Dim>& set,
                             const particles::NeighbourSearch<Dim>& search, const Kernel& W,
                             const Eigen::Matrix<double, Dim, 1>& gravity,
                             std::vector<double>& pressure) {
    const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t w = 0; w < n; ++w) {
        if (set.kindOf(w) != particles::Kind::fluid) {
            const auto sums =
                models::adamiSums(set, search, W, pressure, static_cast<std::size_t>(w));
            pressure[w] = std::max(0.0, sums.wallPressure(gravity));
        }
    }
}

} // namespace sluice::iisph
