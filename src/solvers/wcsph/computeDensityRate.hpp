#pragma once
// The density rate of every fluid particle: the continuity equation 3-10 with the delta-SPH
// density-diffusion term,
//
//   d rho_a/dt = sum_b m_b v_ab . grad_a W_ab
//              + 2 delta h c0 sum_{b fluid} D_ab (r_ab . grad_a W_ab) / (r_ab^2 + eta^2) m_b /
//              rho_b
//
// with D_ab the Diffusion model's density difference. The integrators call it with the velocity
// after the first kick (see integration/Leapfrog.hpp), which is what makes the density
// update time-reversible; a density rate from the same velocities as the accelerations would
// integrate the acoustic waves by forward Euler, which grows without bound. Each particle
// writes only its own rate: no atomics.

#include "models/continuity/ContinuityEquation.hpp"
#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"

#include <cmath>
#include <type_traits>
#include <vector>

namespace sluice::wcsph {

/// densityDiffusion.model: none
struct NoDiffusion {};

struct DiffusionParameters {
    double scale;       ///< 2 delta h c0 [m^2/s]
    double eta2;        ///< eta^2 [m^2]
    double rho0OverC02; ///< rho0 / c0^2 [kg s^2/m^5]
};

template <int Dim, class Kernel, class Diffusion>
void computeDensityRate(const particles::ParticleSet<Dim>& set,
                        const particles::NeighbourSearch<Dim>& search, const Kernel& W,
                        const DiffusionParameters& p, const Eigen::Matrix<double, Dim, 1>& gravity,
                        std::vector<double>& densityRate) {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t a = 0; a < n; ++a) {
        if (set.kindOf(a) != particles::Kind::fluid) {
            densityRate[a] = 0.0;
            continue;
        }
        const Vec xa = set.position[a];
        const Vec va = set.velocity[a];
        const double rhoa = set.density[a];
        double rate = 0.0;
        for (const auto b : search.neighbours(a)) {
            const Vec rab = search.separation(xa, set.position[b]);
            const double r2 = rab.squaredNorm();
            const Vec gradW = W.F(std::sqrt(r2)) * rab;
            const double mb = set.mass[b];
            rate += models::ContinuityEquation::pair(mb, Vec(va - set.velocity[b]), gradW);
            if constexpr (!std::is_same_v<Diffusion, NoDiffusion>) {
                if (set.kindOf(b) == particles::Kind::fluid) {
                    const double rhob = set.density[b];
                    const double d = Diffusion::difference(rhoa, rhob, rab, gravity, p.rho0OverC02);
                    rate += p.scale * d * rab.dot(gradW) / (r2 + p.eta2) * mb / rhob;
                }
            }
        }
        densityRate[a] = rate;
    }
}

} // namespace sluice::wcsph
