#pragma once
// The pressure acceleration of IISPH (Ihmsen et al. 2014, Eq. 8; formulation §5 step 9), the
// symmetric form over fluid and wall neighbours b alike,
//
//   a^p_i = -sum_b m_b (p_i / rho_i^2 + p_b / rho_b^2) grad W_ib                    [m/s^2]
//
// walls taking the pressure extrapolateWallPressure gives them and rho_b = rho0. Walls get no
// pressure acceleration. Used by every Jacobi sweep and by the final integration.

#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"

#include <vector>

namespace sluice::iisph {

template <int Dim, class Kernel>
void pressureAcceleration(const particles::ParticleSet<Dim>& set,
                          const particles::NeighbourSearch<Dim>& search, const Kernel& W,
                          const std::vector<double>& pressure,
                          std::vector<Eigen::Matrix<double, Dim, 1>>& acceleration) {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (set.kindOf(i) != particles::Kind::fluid) {
            acceleration[i] = Vec::Zero();
            continue;
        }
        const double rhoi = set.density[i];
        const double pi = pressure[i] / (rhoi * rhoi);
        Vec a = Vec::Zero();
        for (const auto b : search.neighbours(i)) {
            const Vec rib = search.separation(set.position[i], set.position[b]);
            const double rhob = set.density[b];
            a -= (set.mass[b] * (pi + pressure[b] / (rhob * rhob)) * W.F(rib.norm())) * rib;
        }
        acceleration[i] = a;
    }
}

} // namespace sluice::iisph
