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
#include "particles/PairLanes.hpp"
#include "particles/ParticleSet.hpp"

#include <array>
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
    constexpr bool diffuses = !std::is_same_v<Diffusion, models::NoDiffusion>;
    const auto n = static_cast<std::ptrdiff_t>(set.size());
    // The neighbours of a particle run in vector lanes (omp simd, particles/PairLanes.hpp): the
    // pair's body works on numbers and has no branch (the fluid-only diffusion is a select). The
    // lanes' partial sums are added in a fixed order: the rate does not depend on the number of
    // threads.
    const particles::PairLanes<Dim> positions(set.position, search);
    const double* const v = set.velocity.data()->data(); // Dim doubles each, as the positions
    std::array<double, Dim> g{};
    for (int k = 0; k < Dim; ++k) {
        g[k] = gravity[k];
    }
    particles::withPeriodicity(search, [&](auto periodic) {
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t a = 0; a < n; ++a) {
            if (set.kindOf(a) != particles::Kind::fluid) {
                densityRate[a] = 0.0;
                continue;
            }
            const auto xa = positions.at(a);
            const auto va = particles::laneComponents<Dim>(v, a);
            const double rhoa = set.density[a];
            const auto list = search.neighbours(a);
            const auto* const neighbour = list.data();
            const auto count = static_cast<std::ptrdiff_t>(list.size());
            double rate = 0.0;
#pragma omp simd reduction(+ : rate)
            for (std::ptrdiff_t j = 0; j < count; ++j) {
                const std::size_t b = neighbour[j];
                double r[Dim]; // r_ab
                const double r2 =
                    positions.template separation<decltype(periodic)::value>(xa, b, r);
                // One pass over the components: grad_a W_ab = F r_ab, so v_ab . grad W is
                // F (v_ab . r_ab) and r_ab . grad W is F r^2.
                double vDotR = 0.0, gDotR = 0.0;
                for (int k = 0; k < Dim; ++k) {
                    vDotR += (va[k] - v[Dim * b + k]) * r[k];
                    gDotR += g[k] * r[k];
                }
                const double F = W.F(std::sqrt(r2));
                const double mb = set.mass[b];
                rate += models::ContinuityEquation::pair(mb, F * vDotR);
                if constexpr (diffuses) {
                    const double d = models::densityDiffusion<Diffusion>(p, rhoa, set.density[b],
                                                                         mb, r2, F * r2, gDotR);
                    rate += set.kindOf(b) == particles::Kind::fluid ? d : 0.0;
                }
            }
            densityRate[a] = rate;
        }
    });
}

} // namespace sluice::wcsph
