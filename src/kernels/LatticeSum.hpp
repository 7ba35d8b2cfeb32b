// SPDX-License-Identifier: Apache-2.0
#pragma once
// latticeSum: the sum of term(i, n) over the points (i, j, k) dx of a square (2D) or cubic (3D)
// lattice of spacing dx around the origin, out to a kernel's support radius, n = i^2 + j^2 + k^2
// (the squared distance in dx^2), in one fixed order. The lattice constants of
// the solvers use it: IISPH's kernel sum dx^d sum W (IisphSolver::latticeKernelSum) and Morris's
// second moment (MorrisViscosity::latticeMoment).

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

} // namespace sluice::kernels
