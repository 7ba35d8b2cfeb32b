// SPDX-License-Identifier: Apache-2.0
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
// The parts that do not depend on the pressures, sum_f W_wf and the gravity term, are taken
// once per step (WallExtrapolation).

#include "models/boundary/AdamiWall.hpp"
#include "solvers/iisph/PairKernels.hpp"

#include <algorithm>
#include <vector>

namespace sluice::iisph {

struct WallExtrapolation {
    std::vector<double> sumW;        ///< sum_f W_wf [1/m^d]
    std::vector<double> hydrostatic; ///< g . sum_f rho_f r_wf W_wf [Pa/m^d]
};

template <int Dim>
void prepareWallExtrapolation(
    const particles::ParticleSet<Dim>& set, const particles::NeighbourSearch<Dim>& search,
    const PairKernels<Dim>& k, const Eigen::Matrix<double, Dim, 1>& gravity, WallExtrapolation& e,
    const std::vector<Eigen::Matrix<double, Dim, 1>>* acceleration = nullptr) {
    const auto n = static_cast<std::ptrdiff_t>(set.size());
    e.sumW.assign(set.size(), 0.0);
    e.hydrostatic.assign(set.size(), 0.0);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t w = 0; w < n; ++w) {
        if (set.kindOf(w) == particles::Kind::fluid) {
            continue;
        }
        const auto list = search.neighbours(w);
        const auto weights = k.weights(w);
        // Adami's balance is with g - a_w for an accelerating wall.
        const Eigen::Matrix<double, Dim, 1> g =
            acceleration ? Eigen::Matrix<double, Dim, 1>(gravity - (*acceleration)[w]) : gravity;
        double sumW = 0.0, hydrostatic = 0.0;
        for (std::size_t j = 0; j < list.size(); ++j) {
            const auto f = list[j];
            sumW += weights[j];
            hydrostatic += set.density[f] * weights[j] *
                           g.dot(search.separation(set.position[w], set.position[f]));
        }
        e.sumW[w] = sumW;
        e.hydrostatic[w] = hydrostatic;
    }
}

template <int Dim>
void extrapolateWallPressure(const particles::ParticleSet<Dim>& set,
                             const particles::NeighbourSearch<Dim>& search,
                             const PairKernels<Dim>& k, const WallExtrapolation& e,
                             std::vector<double>& pressure) {
    const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t w = 0; w < n; ++w) {
        if (set.kindOf(w) == particles::Kind::fluid) {
            continue;
        }
        if (e.sumW[w] <= 0.0) {
            pressure[w] = 0.0;
            continue;
        }
        const auto list = search.neighbours(w);
        const auto weights = k.weights(w);
        double sumP = 0.0;
        for (std::size_t j = 0; j < list.size(); ++j) {
            sumP += pressure[list[j]] * weights[j];
        }
        pressure[w] = std::max(0.0, models::adamiPressure(sumP, e.hydrostatic[w], e.sumW[w]));
    }
}

} // namespace sluice::iisph
