// SPDX-License-Identifier: Apache-2.0
#pragma once
// PairLanes: the separations r_ab = x_a - x_b of a pair loop whose neighbours run in vector lanes
// (#pragma omp simd over one particle's list). Eigen's own vector code and the periodic test of
// NeighbourSearch::separation keep the compiler from vectorising such a loop, so here the
// positions are read as arrays of Dim doubles, and the loop is made twice (withPeriodicity):
// without periodic directions r_ab is x_a - x_b, with them its minimum image along every
// direction (a direction that does not wrap has period 0, which leaves the component as it is,
// to the bit). The components and r^2 are formed in the order Eigen forms them, so a loop the
// compiler leaves scalar gives the bits NeighbourSearch::separation and squaredNorm() give.

#include "particles/NeighbourSearch.hpp"

#include <array>
#include <type_traits>
#include <vector>

namespace sluice::particles {

/// The Dim components of entry a of an array of Dim-double vectors (positions, velocities), to
/// hold in registers over a particle's list.
template <int Dim>
std::array<double, Dim> laneComponents(const double* x, std::size_t a) {
    std::array<double, Dim> xa{};
    for (int k = 0; k < Dim; ++k) {
        xa[k] = x[Dim * a + k];
    }
    return xa;
}

template <int Dim>
class PairLanes {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;
    static_assert(sizeof(Vec) == Dim * sizeof(double), "positions are read as Dim doubles each");

    PairLanes(const std::vector<Vec>& position, const NeighbourSearch<Dim>& search)
        : x_(position.data()->data()) {
        for (int k = 0; k < Dim; ++k) {
            period_[k] = search.period(k);
            inversePeriod_[k] = search.inversePeriod(k);
        }
    }

    /// Particle a's position, to hold in registers over its list.
    std::array<double, Dim> at(std::size_t a) const { return laneComponents<Dim>(x_, a); }

    /// r = x_a - x_b (its minimum image where periodic), returning r^2.
    template <bool periodic>
    double separation(const std::array<double, Dim>& xa, std::size_t b, double (&r)[Dim]) const {
        double r2 = 0.0;
        for (int k = 0; k < Dim; ++k) {
            r[k] = xa[k] - x_[Dim * b + k];
            if constexpr (periodic) {
                r[k] = minimumImage(r[k], period_[k], inversePeriod_[k]);
            }
            r2 += r[k] * r[k];
        }
        return r2;
    }

private:
    const double* x_;
    std::array<double, Dim> period_{}, inversePeriod_{};
};

/// loop(std::true_type{}) where a direction of `search` is periodic, else
/// loop(std::false_type{}): a pair loop made twice, so that the usual one has no minimum image.
template <int Dim, class Loop>
void withPeriodicity(const NeighbourSearch<Dim>& search, Loop&& loop) {
    if (search.anyPeriodic()) {
        loop(std::true_type{});
    } else {
        loop(std::false_type{});
    }
}

} // namespace sluice::particles
