// SPDX-License-Identifier: Apache-2.0
#pragma once
// IISPH procedure "predict advection", the non-pressure forces (Ihmsen et al. 2014,
// Algorithm 2; doc/theory.md §10.2, step 2): gravity plus the viscosity model's pair terms (Morris
// 3-19 or Cleary 3-20), walls entering with a no-slip velocity mirrored through the fluid's
// (Adami et al. 2012),
//
//   a_np,i = g + sum_b viscosity.pair(m_b, rho_i, rho_b, r_ib, |r_ib|^2, v_i - v_b, grad W_ib)
//   v_w    = 2 v_w - sum_f W_wf v_f / sum_f W_wf                   (walls, in viscousVelocity)
//
// with the pair kernels of the step (PairKernels.hpp) and the wall weights' sums
// (WallExtrapolation).

#include "models/boundary/AdamiWall.hpp"
#include "solvers/iisph/PairKernels.hpp"
#include "solvers/iisph/extrapolateWallPressure.hpp"

#include <vector>

namespace sluice::iisph {

template <int Dim, class Viscosity>
void nonPressureAcceleration(const particles::ParticleSet<Dim>& set,
                             const particles::NeighbourSearch<Dim>& search,
                             const PairKernels<Dim>& k, const WallExtrapolation& walls,
                             const Viscosity& viscosity,
                             const Eigen::Matrix<double, Dim, 1>& gravity,
                             std::vector<Eigen::Matrix<double, Dim, 1>>& viscousVelocity,
                             std::vector<Eigen::Matrix<double, Dim, 1>>& acceleration) {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t w = 0; w < n; ++w) {
        if (set.kindOf(w) == particles::Kind::fluid) {
            viscousVelocity[w] = set.velocity[w];
            continue;
        }
        const auto list = search.neighbours(w);
        const auto weights = k.weights(w);
        Vec sumV = Vec::Zero();
        for (std::size_t j = 0; j < list.size(); ++j) {
            sumV += weights[j] * set.velocity[list[j]];
        }
        viscousVelocity[w] = models::adamiVelocity(set.velocity[w], sumV, walls.sumW[w]);
    }
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (set.kindOf(i) != particles::Kind::fluid) {
            acceleration[i] = Vec::Zero();
            continue;
        }
        const auto list = search.neighbours(i);
        const auto gradients = k.gradients(i);
        const double rhoi = set.density[i];
        Vec a = gravity;
        for (std::size_t j = 0; j < list.size(); ++j) {
            const auto b = list[j];
            const Vec rib = search.separation(set.position[i], set.position[b]);
            a += viscosity.pair(set.mass[b], rhoi, set.density[b], rib, rib.squaredNorm(),
                                Vec(set.velocity[i] - viscousVelocity[b]), gradients[j]);
        }
        acceleration[i] = a;
    }
}

} // namespace sluice::iisph
