// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the SUNDIALS users of the solvers share (ImplicitViscosity.cpp, Gmres.cpp): a dot
// product summed in a fixed order, over one rank's vector or over the ranks' MPI vector, and a
// status check that throws.

#include "core/Parallel.hpp"
#include "parallel/Communicator.hpp"

#include <nvector/nvector_mpiplusx.h>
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

/// The same for SUNDIALS' MPI vector (nvector_mpiplusx): each rank's part in a fixed order,
/// then the ranks' sums in rank order, so that a run on N ranks repeats its iterations bit for
/// bit.
inline double rankOrderedDotProduct(N_Vector x, N_Vector y) {
    const double mine =
        orderedDotProduct(N_VGetLocalVector_MPIPlusX(x), N_VGetLocalVector_MPIPlusX(y));
    return parallel::sumInRankOrder(*static_cast<MPI_Comm*>(N_VGetCommunicator(x)), mine);
}

inline void check(int status, const char* what) {
    if (status < 0) {
        throw std::runtime_error(std::string("SUNDIALS: ") + what + " failed (" +
                                 std::to_string(status) + ")");
    }
}

} // namespace sluice::solvers::sundials
