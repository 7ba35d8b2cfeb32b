// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the SUNDIALS users of the solvers share (ImplicitViscosity.cpp, Gmres.cpp): a dot
// product summed in a fixed order, and a status check that throws.

#include "core/Parallel.hpp"

#include <sundials/sundials_nvector.h>

#include <stdexcept>
#include <string>

namespace sluice::solvers::sundials {

/// N_VDotProd in a fixed order (core/Parallel.hpp), in place of the OpenMP vector's reduction:
/// the Krylov solvers' dot products decide their iteration counts, which a restart must repeat.
inline double orderedDotProduct(N_Vector x, N_Vector y) {
    const double* xd = N_VGetArrayPointer(x);
    const double* yd = N_VGetArrayPointer(y);
    return core::orderedSum(N_VGetLength(x), [&](std::ptrdiff_t i) { return xd[i] * yd[i]; });
}

inline void check(int status, const char* what) {
    if (status < 0) {
        throw std::runtime_error(std::string("SUNDIALS: ") + what + " failed (" +
                                 std::to_string(status) + ")");
    }
}

} // namespace sluice::solvers::sundials
