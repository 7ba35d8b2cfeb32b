// SPDX-License-Identifier: Apache-2.0
#pragma once
// PairKernels: the kernel values of the IISPH pair loops, evaluated once per step after the
// neighbour search and read by predictAdvection, every Jacobi sweep of pressureSolve and
// integration (which would otherwise evaluate each pair's kernel 2L + 3 times in a step of L
// sweeps). One number per entry of the neighbour lists, in their order:
//
//   fluid particle i:  F(r_ib), so that grad W_ib = F(r_ib) r_ib   (gradients(i))
//   wall particle w:   W_wf (its list holds only fluid neighbours)  (weights(w))
//
// A gradient is formed where it is used from F(r_ib) and r_ib = x_i - x_b, which the positions
// give again (the same operations as when F was evaluated, so the same bits). The cache is a
// third of a gradient cache's size (IISPH on the 200 k benchmark scene: 445 instead of 1 152
// bytes per particle), at a cost in speed: the sweeps gather the neighbours' positions where
// they streamed gradients, 19.6 instead of 16.8 ms per pressure iteration there on 2 threads
// (bench/README.md, "Memory per particle"). The positions must not move between
// computePairKernels and the last use.

#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"

#include <span>
#include <vector>

namespace sluice::iisph {

/// The kernel gradients grad W_ib of one fluid particle i's neighbours, in list order.
template <int Dim>
class PairGradients {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;
    using Index = typename particles::NeighbourSearch<Dim>::Index;

    PairGradients(const double* F, std::span<const Index> list, const Vec& xi, const Vec* x,
                  const particles::NeighbourSearch<Dim>& search)
        : F_(F)
        , list_(list)
        , xi_(xi)
        , x_(x)
        , periodic_(search.anyPeriodic())
        , search_(search) {}

    /// grad W_ib of the j-th neighbour b (r_ib as separation() makes it: x_i - x_b where no
    /// direction is periodic, a test the loops over j can take out of themselves).
    Vec operator[](std::size_t j) const {
        const Vec& xb = x_[list_[j]];
        return F_[j] * (periodic_ ? search_.separation(xi_, xb) : Vec(xi_ - xb));
    }
    /// F(r_ib) of the j-th neighbour, grad W_ib = F(r_ib) r_ib.
    double F(std::size_t j) const { return F_[j]; }
    std::size_t size() const { return list_.size(); }

private:
    const double* F_;
    std::span<const Index> list_;
    Vec xi_;
    const Vec* x_;
    bool periodic_;
    const particles::NeighbourSearch<Dim>& search_;
};

template <int Dim>
struct PairKernels {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    std::vector<double> value; ///< per list entry: F(r_ib) [1/m^(d+2)] or W_wf [1/m^d]
    const particles::NeighbourSearch<Dim>* search = nullptr; ///< whose lists these follow
    const std::vector<Vec>* position = nullptr;              ///< the positions they were of

    /// grad W_ib over the neighbours of fluid particle i.
    PairGradients<Dim> gradients(std::size_t i) const {
        return {value.data() + search->listOffset(i), search->neighbours(i), (*position)[i],
                position->data(), *search};
    }
    /// W_wf over the (fluid) neighbours of wall particle w.
    std::span<const double> weights(std::size_t w) const {
        return {value.data() + search->listOffset(w), search->neighbours(w).size()};
    }
    std::size_t memoryBytes() const { return value.capacity() * sizeof(double); }
};

template <int Dim, class Kernel>
void computePairKernels(const particles::ParticleSet<Dim>& set,
                        const particles::NeighbourSearch<Dim>& search, const Kernel& W,
                        PairKernels<Dim>& k) {
    const std::size_t n = set.size();
    // Every value is written anew: a cache too small is given back before a larger one (5 %
    // more than needed, not twice: std::vector's growth) is made, so that two never live at once.
    const std::size_t entries = search.entryCount();
    if (k.value.capacity() < entries) {
        k.value = {};
        k.value.reserve(entries + entries / 20);
    }
    k.value.resize(entries);
    k.search = &search;
    k.position = &set.position;
    const auto m = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < m; ++i) {
        const auto list = search.neighbours(i);
        const bool fluid = set.kindOf(i) == particles::Kind::fluid;
        double* v = k.value.data() + search.listOffset(i);
        for (const auto b : list) {
            const double r = search.separation(set.position[i], set.position[b]).norm();
            *v++ = fluid ? W.F(r) : W.W(r);
        }
    }
}

} // namespace sluice::iisph
