// SPDX-License-Identifier: Apache-2.0
#pragma once
// latticeSum: the sum of term(i, n) over the points (i, j, k) dx of a square (2D) or cubic (3D)
// lattice of spacing dx around the origin, out to a kernel's support radius, n = i^2 + j^2 + k^2
// (the squared distance in dx^2), in one fixed order. The lattice constants of
// the solvers use it: IISPH's kernel sum dx^d sum W (IisphSolver::latticeKernelSum), Morris's
// second moment (MorrisViscosity::latticeMoment) and the gradient moment below.

#include <cmath>

namespace sluice::kernels {

template <int Dim, class Term>
double latticeSum(double supportRadius, double dx, Term&& term) {
    const int reach = static_cast<int>(std::ceil(supportRadius / dx));
    const int reachZ = Dim == 3 ? reach : 0;
    double sum = 0.0;
    for (int k = -reachZ; k <= reachZ; ++k) {
        for (int j = -reach; j <= reach; ++j) {
            for (int i = -reach; i <= reach; ++i) {
                sum += term(i, i * i + j * j + k * k);
            }
        }
    }
    return sum;
}

/// The first moment of the kernel gradient on the lattice,
///
///   M = dx^d sum_b (x_b - x_a)_x (grad_a W_ab)_x = -dx^d sum_b (i dx)^2 F(r_b)   [-],
///
/// the factor by which the SPH gradient sum_b V_b (f_b - f_a) grad_a W_ab of a linear field f
/// falls short on the lattice (1 in the continuum; 0.974 for Wendland C2 at h/dx 1.3 in 2D,
/// doc/theory.md §5.4). Kernel::F(r) = (dW/dr) / r.
template <int Dim, class Kernel>
double latticeGradientMoment(const Kernel& W, double dx) {
    return std::pow(dx, Dim) * latticeSum<Dim>(W.supportRadius(), dx, [&](int i, int n) {
               return n > 0 ? -dx * dx * i * i * W.F(dx * std::sqrt(double(n))) : 0.0;
           });
}

} // namespace sluice::kernels
