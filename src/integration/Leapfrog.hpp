// SPDX-License-Identifier: Apache-2.0
#pragma once
// Time integration of the particle equations (doc/theory.md §8).
//
// Density is integrated like a position and velocity like a momentum, so that the pair
// (continuity, pressure gradient) is integrated by a Stoermer-Verlet / symplectic-Euler
// splitting; both schemes use one acceleration per step and the density rate taken with the
// velocity after the first kick:
//
// leapfrog (kick-drift-kick, second order, the default):
//   v^{n+1/2} = v^n + dt/2 a^n
//   rho^{n+1} = rho^n + dt (d rho/dt)(x^n, v^{n+1/2})
//   x^{n+1}   = x^n + dt v^{n+1/2}
//   v^{n+1}   = v^{n+1/2} + dt/2 a(x^{n+1}, rho^{n+1}, v^{n+1/2})
// symplecticEuler (first order, Rocky's scheme, seed Eq. 3-11):
//   v^{n+1} = v^n + dt a^n,  rho^{n+1} = rho^n + dt (d rho/dt)(x^n, v^{n+1}),
//   x^{n+1} = x^n + dt v^{n+1}
//
// A density rate taken with the same velocities as the acceleration would integrate sound
// waves by forward Euler: their amplitude would grow every step (a resting tank blows up).
// The acceleration at the end of a step is kept for the next one (and written with each time
// directory, so a restart continues bit for bit). Only fluid particles are integrated; moving
// walls (kind 2) drift with their own velocity.
//
// Example specification (system/sphDict):
//   integrator:
//     type: leapfrog      # or symplecticEuler

#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"

#include <cmath>
#include <optional>
#include <vector>

namespace sluice::integration {

enum class Scheme { leapfrog, symplecticEuler };

/// The fractions of dt of the first and the second kick.
inline std::pair<double, double> kickFractions(Scheme s) {
    return s == Scheme::leapfrog ? std::pair{0.5, 0.5} : std::pair{1.0, 0.0};
}

/// v += dt a for fluid particles.
template <int Dim>
void kick(particles::ParticleSet<Dim>& set, const std::vector<Eigen::Matrix<double, Dim, 1>>& a,
          double dt) {
    const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (set.kindOf(i) == particles::Kind::fluid) {
            set.velocity[i] += dt * a[i];
        }
    }
}

/// rho += dt drho/dt for fluid particles.
template <int Dim>
void advanceDensity(particles::ParticleSet<Dim>& set, const std::vector<double>& densityRate,
                    double dt) {
    const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (set.kindOf(i) == particles::Kind::fluid) {
            set.density[i] += dt * densityRate[i];
        }
    }
}

/// x += dt v for fluid particles and moving walls, wrapped into the periodic directions.
template <int Dim>
void drift(particles::ParticleSet<Dim>& set, double dt,
           const std::optional<particles::PeriodicDomain<Dim>>& domain) {
    const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (set.kindOf(i) == particles::Kind::wall) {
            continue;
        }
        set.position[i] += dt * set.velocity[i];
        if (domain) {
            for (int k = 0; k < Dim; ++k) {
                if (domain->periodic[k]) {
                    const double length = domain->max[k] - domain->min[k];
                    double& x = set.position[i][k];
                    if (x < domain->min[k] || x >= domain->max[k]) {
                        x -= length * std::floor((x - domain->min[k]) / length);
                    }
                }
            }
        }
    }
}

} // namespace sluice::integration
