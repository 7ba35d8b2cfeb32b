// SPDX-License-Identifier: Apache-2.0
#pragma once
// ParticleStateVector: a SUNDIALS N_Vector whose data is a particle state (positions,
// velocities, densities) held in the same std::vector types as particles::ParticleSet. An
// ARKODE stage vector can then be swapped into a ParticleSet and back (std::vector::swap, O(1))
// around a right-hand-side evaluation, so no stage is ever copied into or out of the particle
// arrays (swapInto). The vector operations ARKODE's ERKStep needs work on the three arrays
// as one list of doubles, in parallel with OpenMP.
//
// Over the ranks of a parallel run (RankReductions) each rank's state holds its owned particles
// and after them its ghosts. The element-wise operations treat the ghosts as any particle (their
// rates are their owners', so they keep their owners' state); the reductions (norms, dot
// products, minimum) count the owned particles only, summed over the ranks in rank order.

#include "particles/ParticleSet.hpp"

#include <cstddef>
#include <functional>
#include <vector>

struct _generic_N_Vector;
struct _SUNContext;

namespace sluice::integration {

/// The reductions of a state spread over the ranks of a parallel run.
struct RankReductions {
    std::function<std::size_t()> owned; ///< this rank's owned particles, the first of its state
    std::function<double(double)> sum;  ///< over the ranks, in rank order
    std::function<double(double)> max;  ///< over the ranks
};

template <int Dim>
struct ParticleState {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    std::vector<Vec> position;             ///< [m]
    std::vector<Vec> velocity;             ///< [m/s]
    std::vector<double> density;           ///< [kg/m^3]
    const RankReductions* ranks = nullptr; ///< a parallel run's (clones share it), or null

    /// Exchanges the arrays with those of `set` (O(1), no copy).
    void swapWith(particles::ParticleSet<Dim>& set) {
        position.swap(set.position);
        velocity.swap(set.velocity);
        density.swap(set.density);
    }
};

/// A new N_Vector of n particles (zeros), owned by the caller (N_VDestroy frees it); over the
/// ranks of a parallel run with their reductions.
template <int Dim>
_generic_N_Vector* newParticleStateVector(std::size_t n, _SUNContext* context,
                                          const RankReductions* ranks = nullptr);

/// The state an N_Vector made by newParticleStateVector (or cloned from one) holds.
template <int Dim>
ParticleState<Dim>& particleState(_generic_N_Vector* v);

} // namespace sluice::integration
