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
#include "models/corrections/ParticleShifting.hpp"
#include "solvers/common/ImplicitViscosity.hpp"
#include "solvers/iisph/IisphFields.hpp"
#include "solvers/iisph/PairKernels.hpp"
#include "solvers/iisph/extrapolateWallPressure.hpp"

#include <cmath>
#include <vector>

namespace sluice::iisph {

/// a_np of every fluid particle, and with it, at these positions and densities, the
/// particle-shifting model's sums (its finish() per particle; models::NoShifting's are empty) and
/// the rows of an implicit viscous step (solvers::ImplicitRows; NoImplicitRows: none), so that
/// neither the shift nor the viscous solve before the drift needs a pair loop of its own.
template <int Dim, class Kernel, class Viscosity, class Shifting, class ImplicitRows>
void nonPressureAcceleration(
    const particles::ParticleSet<Dim>& set, const particles::NeighbourSearch<Dim>& search,
    const PairKernels<Dim>& k, const WallExtrapolation& walls, const Kernel& W,
    const Viscosity& viscosity, const Shifting& shifting, models::ShiftScratch<Dim>& shiftScratch,
    const ImplicitRows& implicitRows, const Eigen::Matrix<double, Dim, 1>& gravity,
    std::vector<Eigen::Matrix<double, Dim, 1>>& viscousVelocity,
    std::vector<Eigen::Matrix<double, Dim, 1>>& acceleration, const RankExchange<Dim>& ranks = {}) {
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
    ranks.refresh(viscousVelocity); // the fluid's terms read the ghost walls' too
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
        typename Shifting::template Sums<Dim> shiftSums;
        auto row = implicitRows.begin(static_cast<std::size_t>(i));
        for (std::size_t j = 0; j < list.size(); ++j) {
            const auto b = list[j];
            const Vec rib = search.separation(set.position[i], set.position[b]);
            const double r2 = rib.squaredNorm();
            const Vec gradW = gradients[j];
            a += viscosity.pair(set.mass[b], rhoi, set.density[b], rib, r2,
                                Vec(set.velocity[i] - viscousVelocity[b]), gradW);
            shifting.addPair(shiftSums, W, rib, std::sqrt(r2), gradW, shiftScratch,
                             static_cast<std::size_t>(b));
            implicitRows.addPair(row, rhoi, rib, r2, gradients.F(j), static_cast<std::size_t>(b));
        }
        acceleration[i] = a;
        shifting.finish(shiftSums, static_cast<std::size_t>(i), shiftScratch);
        implicitRows.finish(row, static_cast<std::size_t>(i));
    }
    ranks.refresh(acceleration);
}

} // namespace sluice::iisph
