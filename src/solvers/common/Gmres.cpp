// SPDX-License-Identifier: Apache-2.0
// The SUNDIALS side of Gmres: SUNLinSol_SPGMR over vectors that wrap the caller's arrays
// (SundialsSupport.hpp: OpenMP vectors, or over the ranks SUNDIALS' MPI vector).

#include "Gmres.hpp"

#include "solvers/common/SundialsSupport.hpp"

#include <nvector/nvector_openmp.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include <omp.h>

#include <algorithm>

namespace sluice::solvers {

using sundials::check;

Gmres::Gmres(int maxIterations, const parallel::Communicator* ranks)
    : maxIterations_(maxIterations)
    , ranks_(ranks) {
    check(SUNContext_Create(nullptr, &context_), "SUNContext_Create");
}

Gmres::~Gmres() {
    destroy();
    SUNContext_Free(&context_);
}

void Gmres::destroy() {
    if (solver_) {
        SUNLinSolFree(solver_);
        solver_ = nullptr;
    }
    sundials::destroyVectors(vectors_);
    sundials::destroyVectors(local_);
}

void Gmres::resize(std::size_t n) {
    if (!sundials::remakeVectors(n != size_ || !solver_, ranks_)) {
        return;
    }
    destroy();
    size_ = n;
    x_ = sundials::makeVector(context_, n, nullptr, ranks_, local_);
    b_ = sundials::makeVector(context_, n, nullptr, ranks_, local_);
    vectors_ = {x_, b_};
    // A Krylov basis of at most 50 vectors, restarted to reach maxIterations.
    const int basis = std::min(maxIterations_, 50);
    solver_ = SUNLinSol_SPGMR(b_, SUN_PREC_RIGHT, basis, context_);
    if (!solver_) {
        throw std::runtime_error("SUNDIALS: SUNLinSol_SPGMR failed");
    }
    check(SUNLinSol_SPGMRSetMaxRestarts(solver_, (maxIterations_ + basis - 1) / basis - 1),
          "SPGMRSetMaxRestarts");
    check(SUNLinSol_SPGMRSetGSType(solver_, SUN_MODIFIED_GS), "SPGMRSetGSType");
    check(SUNLinSolSetATimes(solver_, this, &Gmres::applyOperator), "SetATimes");
    check(SUNLinSolSetPreconditioner(solver_, this, nullptr, &Gmres::applyPreconditioner),
          "SetPreconditioner");
    check(SUNLinSolInitialize(solver_), "SUNLinSolInitialize");
}

int Gmres::applyOperator(void* self, N_Vector v, N_Vector z) {
    auto& me = *static_cast<Gmres*>(self);
    (*me.A_)(N_VGetArrayPointer(v), N_VGetArrayPointer(z));
    return 0;
}

int Gmres::applyPreconditioner(void* self, N_Vector r, N_Vector z, double /*tol*/, int /*type*/) {
    auto& me = *static_cast<Gmres*>(self);
    (*me.preconditioner_)(N_VGetArrayPointer(r), N_VGetArrayPointer(z));
    return 0;
}

Gmres::Result Gmres::solve(std::vector<double>& x, std::vector<double>& b, std::size_t rows,
                           const Apply& A, const Apply& preconditioner, double tolerance) {
    resize(rows);
    A_ = &A;
    preconditioner_ = &preconditioner;
    N_VSetArrayPointer(x.data(), x_);
    N_VSetArrayPointer(b.data(), b_);
    check(SUNLinSolSetZeroGuess(solver_, SUNFALSE), "SetZeroGuess");
    const int status = SUNLinSolSolve(solver_, nullptr, x_, b_, tolerance);
    check(status, "SUNLinSolSolve (SPGMR)");
    Result r;
    r.iterations = SUNLinSolNumIters(solver_);
    r.residual = SUNLinSolResNorm(solver_);
    r.converged = status == SUNLS_SUCCESS;
    return r;
}

} // namespace sluice::solvers
