// SPDX-License-Identifier: Apache-2.0
#pragma once
// PairKernels: the kernel values of the IISPH pair loops, evaluated once per step after the
// neighbour search and read by predictAdvection, every Jacobi sweep of pressureSolve and
// integration (which would otherwise evaluate each pair's kernel gradient 2L + 3 times in a
// step of L sweeps):
//
//   gradients(i)  grad W_ib for a fluid particle i, in the order of search.neighbours(i)
//   weights(w)    W_wf for a wall particle w, whose list holds only fluid neighbours
//
// The positions must not move between computePairKernels and the last use.

#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"

#include <span>
#include <vector>

namespace sluice::iisph {

template <int Dim>
struct PairKernels {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    std::vector<std::size_t> gradientStart; ///< n + 1 offsets into gradient (fluid rows only)
    std::vector<Vec> gradient;              ///< [1/m^(d+1)]
    std::vector<std::size_t> weightStart;   ///< n + 1 offsets into weight (wall rows only)
    std::vector<double> weight;             ///< [1/m^d]

    std::span<const Vec> gradients(std::size_t i) const {
        return {gradient.data() + gradientStart[i], gradientStart[i + 1] - gradientStart[i]};
    }
    std::span<const double> weights(std::size_t w) const {
        return {weight.data() + weightStart[w], weightStart[w + 1] - weightStart[w]};
    }
    std::size_t memoryBytes() const {
        return (gradientStart.capacity() + weightStart.capacity()) * sizeof(std::size_t) +
               gradient.capacity() * sizeof(Vec) + weight.capacity() * sizeof(double);
    }
};

template <int Dim, class Kernel>
void computePairKernels(const particles::ParticleSet<Dim>& set,
                        const particles::NeighbourSearch<Dim>& search, const Kernel& W,
                        PairKernels<Dim>& k) {
    const std::size_t n = set.size();
    k.gradientStart.resize(n + 1);
    k.weightStart.resize(n + 1);
    k.gradientStart[0] = k.weightStart[0] = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const bool fluid = set.kindOf(i) == particles::Kind::fluid;
        const std::size_t count = search.neighbours(i).size();
        k.gradientStart[i + 1] = k.gradientStart[i] + (fluid ? count : 0);
        k.weightStart[i + 1] = k.weightStart[i] + (fluid ? 0 : count);
    }
    k.gradient.resize(k.gradientStart[n]);
    k.weight.resize(k.weightStart[n]);
    const auto m = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < m; ++i) {
        const auto list = search.neighbours(i);
        const bool fluid = set.kindOf(i) == particles::Kind::fluid;
        std::size_t e = fluid ? k.gradientStart[i] : k.weightStart[i];
        for (const auto b : list) {
            const auto rib = search.separation(set.position[i], set.position[b]);
            const double r = rib.norm();
            if (fluid) {
                k.gradient[e++] = W.F(r) * rib;
            } else {
                k.weight[e++] = W.W(r);
            }
        }
    }
}

} // namespace sluice::iisph
