// SPDX-License-Identifier: Apache-2.0
#pragma once
// The pressure acceleration of IISPH (Ihmsen et al. 2014, Eq. 8; doc/theory.md §10.4), the
// symmetric form over fluid and wall neighbours b alike,
//
//   a^p_i = -sum_b m_b (p_i / rho_i^2 + p_b / rho_b^2) grad W_ib                    [m/s^2]
//
// walls taking the pressure extrapolateWallPressure gives them and rho_b = rho0. Walls get no
// pressure acceleration. Used by every Jacobi sweep and by the final integration.

#include "models/pressure/SymmetricPressureGradient.hpp"
#include "solvers/iisph/IisphFields.hpp"
#include "solvers/iisph/PairKernels.hpp"

#include <vector>

namespace sluice::iisph {

/// Neighbour b's term in a^p_i, with pi = p_i / rho_i^2 and pb = p_b / rho_b^2: Eq. 3-13 without
/// a tensile term.
template <class Vec>
Vec pressurePair(const models::SymmetricPressureGradient& gradient, double mb, double pi, double pb,
                 const Vec& gradW) {
    return gradient.pair(mb, pi, pb, 0.0, gradW);
}

/// f.pressureAcceleration of `pressure`, through f.pressureOverDensity2 (p / rho^2 of every
/// particle, formed once here rather than once per pair).
template <int Dim>
void pressureAcceleration(const particles::ParticleSet<Dim>& set,
                          const particles::NeighbourSearch<Dim>& search, const PairKernels<Dim>& k,
                          const std::vector<double>& pressure, IisphFields<Dim>& f) {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    const auto n = static_cast<std::ptrdiff_t>(set.size());
    auto& q = f.pressureOverDensity2;
    q.resize(set.size());
#pragma omp parallel
    {
#pragma omp for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            q[i] = pressure[i] / (set.density[i] * set.density[i]);
        }
#pragma omp for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            if (set.kindOf(i) != particles::Kind::fluid) {
                f.pressureAcceleration[i] = Vec::Zero();
                continue;
            }
            const auto list = search.neighbours(i);
            const auto gradients = k.gradients(i);
            Vec a = Vec::Zero();
            for (std::size_t j = 0; j < list.size(); ++j) {
                const auto b = list[j];
                a += pressurePair(f.pressureGradient, set.mass[b], q[i], q[b], gradients[j]);
            }
            f.pressureAcceleration[i] = a;
        }
    }
}

} // namespace sluice::iisph
