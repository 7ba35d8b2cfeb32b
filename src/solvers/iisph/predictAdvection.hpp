// SPDX-License-Identifier: Apache-2.0
#pragma once
// IISPH procedure "predict advection" (Ihmsen et al. 2014, Algorithm 2, steps 3 to
// 6; doc/theory.md §10.2), once the non-pressure accelerations a_np (gravity and viscosity) are
// known:
//
//   v*_i   = v_i + dt a_np,i                                                         (3-77)
//   rho*_i = rho^s_i + dt / sigma sum_b m_b (v*_i - v*_b) . grad W_ib                (3-76)
//   rho^s_i = max(rho_i, rho0) where rho_i >= rho0 / 2, rho_i elsewhere
//   d_ii   = -dt^2 / rho_i^2 (sum_j m_j grad W_ij + s sum_k m_k grad W_ik)           [m/Pa]
//   a_ii   = 1 / sigma [sum_j m_j (d_ii - d_ji) . grad W_ij + sum_k m_k d_ii . grad W_ik],
//            d_ji = dt^2 m_i / rho_i^2 grad W_ij
//
// b runs over fluid and wall neighbours, j over fluid, k over walls (walls keep their own
// velocity); sigma is the lattice kernel sum of computeDensity.hpp. The max(rho_i, rho0) is our
// free-surface treatment: near the surface the kernel is cut off and the summed density falls
// short of rho0 (by 17 % in the top row of a resting tank at h/dx = 1.3) although the water is
// not expanded. With rho_i there the top rows took no pressure until they had sunk into the
// rows below; a resting tank's surface dropped by 0.3 dx, the lattice broke up and a particle
// at the top corner crossed the side wall by 0.07 dx. With max(rho_i, rho0) a surface particle
// may still move away (its pressure is clamped at zero) but not be pressed closer than it is.
// Only at the surface of the fluid body, though (rho_i >= rho0 / 2; a plane surface cuts the
// kernel in half): a splash drop treated so took a_ii from one or two neighbours, a pressure of
// 1e9 Pa as it met another, and the 3D dam break blew up at t = 0.352 s. SPlisHSPlasH's DFSPH
// likewise leaves particles with few neighbours out of its divergence constraint. a_ii
// is the diagonal of the system in pressureSolve.hpp, only approximately: a wall's pressure
// (extrapolateWallPressure) depends on p_i with a weight below one, and a_ii counts it as one (s =
// 2 shares of p_i / rho_i^2, as if the wall mirrored p_i). Overestimating |a_ii| only shortens the
// Jacobi steps; the solution is unchanged. Without a free surface (pressureSolver.freeSurface:
// false, projectPressure.hpp) rho^s_i = rho0: the source is the divergence of v* alone.

#include "solvers/iisph/IisphFields.hpp"
#include "solvers/iisph/PairKernels.hpp"

#include <algorithm>

namespace sluice::iisph {

/// Shares of p_i / rho_i^2 that a_ii counts for a wall neighbour (see above).
inline constexpr double wallShares = 2.0;

template <int Dim>
void predictAdvection(const particles::ParticleSet<Dim>& set,
                      const particles::NeighbourSearch<Dim>& search, const PairKernels<Dim>& k,
                      double dt, double sigma, double rho0, bool freeSurface, IisphFields<Dim>& f) {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    const auto n = static_cast<std::ptrdiff_t>(set.size());
    const double dt2 = dt * dt;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        // advectedVelocity holds a_np on entry (IisphFields.hpp)
        f.advectedVelocity[i] = set.kindOf(i) == particles::Kind::fluid
                                    ? Vec(set.velocity[i] + dt * f.advectedVelocity[i])
                                    : set.velocity[i];
    }
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (set.kindOf(i) != particles::Kind::fluid) {
            continue;
        }
        const double rhoi = set.density[i];
        const Vec vi = f.advectedVelocity[i];
        const auto list = search.neighbours(i);
        const auto gradients = k.gradients(i);
        Vec sumGrad = Vec::Zero();
        double divergence = 0.0;
        for (std::size_t j = 0; j < list.size(); ++j) {
            const auto b = list[j];
            const double share = set.kindOf(b) == particles::Kind::fluid ? 1.0 : wallShares;
            sumGrad += (share * set.mass[b]) * gradients[j];
            divergence += set.mass[b] * (vi - f.advectedVelocity[b]).dot(gradients[j]);
        }
        const double start =
            !freeSurface ? rho0 : (rhoi >= 0.5 * rho0 ? std::max(rhoi, rho0) : rhoi);
        f.advectedDensity[i] = start + dt / sigma * divergence;
        if (!freeSurface) {
            continue; // the projection (projectPressure.hpp) has its own diagonal
        }
        const Vec dii = (-dt2 / (rhoi * rhoi)) * sumGrad;
        const double djiScale = dt2 * set.mass[i] / (rhoi * rhoi); // d_ji = djiScale grad W_ij
        double aii = 0.0;
        for (std::size_t j = 0; j < list.size(); ++j) {
            const auto b = list[j];
            const Vec& gradW = gradients[j];
            if (set.kindOf(b) == particles::Kind::fluid) {
                aii += set.mass[b] * (dii - djiScale * gradW).dot(gradW);
            } else {
                aii += set.mass[b] * dii.dot(gradW);
            }
        }
        f.aii[i] = aii / sigma;
    }
}

} // namespace sluice::iisph
