// SPDX-License-Identifier: Apache-2.0
#pragma once
// The density rate of every fluid particle: the continuity equation 3-10 with the delta-SPH
// density-diffusion term of models/corrections/DensityDiffusion.hpp,
//
//   d rho_a/dt = sum_b m_b v_ab . grad_a W_ab + sum_{b fluid} densityDiffusion<Diffusion>(a, b)
//
// The integrators call it with the velocity
// after the first kick (see integration/Leapfrog.hpp), which is what makes the density
// update time-reversible; a density rate from the same velocities as the accelerations would
// integrate the acoustic waves by forward Euler, which grows without bound. Each particle
// writes only its own rate: no atomics.

#include "models/continuity/ContinuityEquation.hpp"
#include "models/corrections/DensityDiffusion.hpp"
#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"

#include <cmath>
#include <type_traits>
#include <vector>

namespace sluice::wcsph {

template <int Dim, class Kernel, class Diffusion>
void computeDensityRate(const particles::ParticleSet<Dim>& set,
                        const particles::NeighbourSearch<Dim>& search, const Kernel& W,
                        const models::DiffusionParameters& p,
                        const Eigen::Matrix<double, Dim, 1>& gravity,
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
            if constexpr (!std::is_same_v<Diffusion, models::NoDiffusion>) {
                if (set.kindOf(b) == particles::Kind::fluid) {
                    rate += models::densityDiffusion<Diffusion>(p, rhoa, set.density[b], mb, rab,
                                                                r2, gradW, gravity);
                }
            }
        }
        densityRate[a] = rate;
    }
}

} // namespace sluice::wcsph
