// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the SUNDIALS users of the solvers share (ImplicitViscosity.cpp, Gmres.cpp): the vectors
// that wrap a caller's array, on one process or over the ranks of a parallel run, with a dot
// product summed in a fixed order, and a status check that throws.

#include "core/Parallel.hpp"
#include "parallel/Communicator.hpp"

#include <nvector/nvector_mpiplusx.h>
#include <nvector/nvector_openmp.h>
#include <sundials/sundials_nvector.h>

#include <omp.h>

#include <stdexcept>
#include <string>
#include <vector>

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

/// A vector over the length doubles at data (nullptr: set later with N_VSetArrayPointer):
/// SUNDIALS' OpenMP vector or, over the ranks of a parallel run, its MPI vector with the OpenMP
/// vector as this rank's part (which the MPI vector does not own: it goes into locals). Its dot
/// product is summed in a fixed order, over the ranks in rank order; the Krylov solvers' work
/// vectors, its clones, inherit that. Collective over the ranks (the MPI vector sums their
/// lengths): every rank makes it, or none.
inline N_Vector makeVector(SUNContext context, std::size_t length, double* data,
                           const parallel::Communicator* ranks, std::vector<N_Vector>& locals) {
    N_Vector v =
        N_VMake_OpenMP(static_cast<sunindextype>(length), data, omp_get_max_threads(), context);
    if (!ranks) {
        v->ops->nvdotprod = orderedDotProduct;
        return v;
    }
    locals.push_back(v);
    MPI_Comm comm = ranks->handle();
    v = N_VMake_MPIPlusX(comm, v, context);
    v->ops->nvdotprod = rankOrderedDotProduct;
    return v;
}

/// Destroys the vectors (the MPI ones before their local parts) and empties the list.
inline void destroyVectors(std::vector<N_Vector>& vectors) {
    for (N_Vector v : vectors) {
        N_VDestroy(v);
    }
    vectors.clear();
}

/// Whether some rank's vectors must be made again (changed on one rank; on every rank when the
/// vectors span ranks).
inline bool remakeVectors(bool changed, const parallel::Communicator* ranks) {
    return ranks ? ranks->any(changed) : changed;
}

inline void check(int status, const char* what) {
    if (status < 0) {
        throw std::runtime_error(std::string("SUNDIALS: ") + what + " failed (" +
                                 std::to_string(status) + ")");
    }
}

} // namespace sluice::solvers::sundials
