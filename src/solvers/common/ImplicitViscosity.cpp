// SPDX-License-Identifier: Apache-2.0
// The SUNDIALS side of ImplicitViscosity: the context, the vectors that wrap the particle
// arrays (no copies; in a parallel run SUNDIALS' MPI vector over the owned particles' part),
// and SUNLinSol_PCG and SUNLinSol_SPGMR with the operator and the preconditioner as callbacks.

#include "ImplicitViscosity.hpp"

#include "core/Parallel.hpp"
#include "solvers/common/GhostedIterate.hpp"
#include "solvers/common/ParallelParticles.hpp"
#include "solvers/common/SundialsSupport.hpp"

#include <nvector/nvector_mpiplusx.h>
#include <nvector/nvector_openmp.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_pcg.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sluice::solvers {

using sundials::check;
using sundials::orderedDotProduct;

namespace {

template <class Vec>
double* data(std::vector<Vec>& v) {
    return v.data()->data();
}

} // namespace

template <int Dim>
ImplicitViscosity<Dim>::ImplicitViscosity(Settings settings)
    : settings_(settings) {
    check(SUNContext_Create(nullptr, &context_), "SUNContext_Create");
}

template <int Dim>
ImplicitViscosity<Dim>::~ImplicitViscosity() {
    destroyVectors();
    SUNContext_Free(&context_);
}

template <int Dim>
void ImplicitViscosity<Dim>::destroyVectors() {
    for (SUNLinearSolver s : {pcg_, gmres_}) {
        if (s) {
            SUNLinSolFree(s);
        }
    }
    pcg_ = gmres_ = nullptr;
    sundials::destroyVectors(vectors_);
    sundials::destroyVectors(local_);
    x_ = b_ = scale_ = nullptr;
}

template <int Dim>
const parallel::Communicator* ImplicitViscosity<Dim>::ranks() const {
    return ranks_ ? &ranks_->communicator() : nullptr;
}

template <int Dim>
std::size_t ImplicitViscosity<Dim>::rowCount(std::size_t n) const {
    return ranks_ ? ranks_->owned() : n;
}

template <int Dim>
const typename ImplicitViscosity<Dim>::Vec* ImplicitViscosity<Dim>::withGhosts(const Vec* v,
                                                                               std::size_t n) {
    if (!ranks_) {
        return v;
    }
    return solvers::iterateWithGhosts(v, size_, n, iterate_,
                                      [this](std::vector<Vec>& all) { ranks_->refresh(all); });
}

template <int Dim>
void ImplicitViscosity<Dim>::refreshGhosts(std::vector<Vec>& v) const {
    if (ranks_) {
        ranks_->refresh(v);
    }
}

template <int Dim>
void ImplicitViscosity<Dim>::ensureSize(std::size_t n, std::size_t rows) {
    rhs_.resize(n);
    inverseMass_.resize(n);
    inverseBlock_.resize(n);
    if (!sundials::remakeVectors(rows != size_ || !pcg_, ranks())) {
        return;
    }
    destroyVectors();
    size_ = rows;
    const std::size_t length = Dim * rows;
    for (auto* v : {&x_, &b_, &scale_}) {
        *v = sundials::makeVector(context_, length, nullptr, ranks(), local_);
        vectors_.push_back(*v);
    }
    pcg_ = SUNLinSol_PCG(b_, SUN_PREC_BOTH, settings_.maxIterations, context_);
    // GMRES keeps a Krylov basis of at most 50 vectors and restarts to reach maxIterations.
    const int basis = std::min(settings_.maxIterations, 50);
    gmres_ = SUNLinSol_SPGMR(b_, SUN_PREC_RIGHT, basis, context_);
    if (!pcg_ || !gmres_) {
        throw std::runtime_error("SUNDIALS: SUNLinSol_PCG or SUNLinSol_SPGMR failed");
    }
    check(SUNLinSol_SPGMRSetMaxRestarts(gmres_, (settings_.maxIterations + basis - 1) / basis - 1),
          "SPGMRSetMaxRestarts");
    check(SUNLinSol_SPGMRSetGSType(gmres_, SUN_MODIFIED_GS), "SPGMRSetGSType");
    for (SUNLinearSolver s : {pcg_, gmres_}) {
        check(SUNLinSolSetATimes(s, this, &ImplicitViscosity::applyOperator), "SetATimes");
        check(SUNLinSolSetPreconditioner(s, this, nullptr, &ImplicitViscosity::applyPreconditioner),
              "SetPreconditioner");
        check(SUNLinSolSetScalingVectors(s, scale_, scale_), "SetScalingVectors");
        check(SUNLinSolInitialize(s), "SUNLinSolInitialize");
    }
}

template <int Dim>
int ImplicitViscosity<Dim>::applyOperator(void* self, N_Vector v, N_Vector z) {
    auto& me = *static_cast<ImplicitViscosity*>(self);
    me.operator_(reinterpret_cast<const Vec*>(N_VGetArrayPointer(v)),
                 reinterpret_cast<Vec*>(N_VGetArrayPointer(z)));
    return 0;
}

template <int Dim>
int ImplicitViscosity<Dim>::applyPreconditioner(void* self, N_Vector r, N_Vector z, double /*tol*/,
                                                int /*type*/) {
    auto& me = *static_cast<ImplicitViscosity*>(self);
    const auto* rv = reinterpret_cast<const Vec*>(N_VGetArrayPointer(r));
    auto* zv = reinterpret_cast<Vec*>(N_VGetArrayPointer(z));
    const auto n = static_cast<std::ptrdiff_t>(me.size_);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t a = 0; a < n; ++a) {
        zv[a] = me.inverseBlock_[a] * rv[a];
    }
    return 0;
}

template <int Dim>
typename ImplicitViscosity<Dim>::Result
ImplicitViscosity<Dim>::runKrylov(particles::ParticleSet<Dim>& set, WallVelocity walls) {
    // The vectors wrap the arrays as they are now (a reorder swaps their storage).
    N_VSetArrayPointer(data(set.velocity), x_);
    N_VSetArrayPointer(data(rhs_), b_);
    N_VSetArrayPointer(data(inverseMass_), scale_);
    // ||rhs|| over the fluid, in velocity units (rhs / m), over the rows of every rank.
    const auto n = static_cast<std::ptrdiff_t>(size_);
    double norm2 = core::orderedSum(n, [&](std::ptrdiff_t a) {
        return set.kindOf(a) == particles::Kind::fluid ? (rhs_[a] / set.mass[a]).squaredNorm()
                                                       : 0.0;
    });
    if (ranks_) {
        norm2 = ranks()->sum(norm2);
    }
    Result r;
    const double norm = std::sqrt(norm2);
    if (norm == 0.0) {
        // v* = 0 with the walls at rest: the solution is v = 0, which the warm start may not be.
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t a = 0; a < n; ++a) {
            if (set.kindOf(a) == particles::Kind::fluid) {
                set.velocity[a] = Vec::Zero();
            }
        }
        return r;
    }
    SUNLinearSolver solver = walls == WallVelocity::fixed ? pcg_ : gmres_;
    check(SUNLinSolSetZeroGuess(solver, SUNFALSE), "SetZeroGuess");
    const int status = SUNLinSolSolve(solver, nullptr, x_, b_, settings_.tolerance * norm);
    check(status, walls == WallVelocity::fixed ? "SUNLinSolSolve (PCG)" : "SUNLinSolSolve (SPGMR)");
    r.iterations = SUNLinSolNumIters(solver);
    r.residual = SUNLinSolResNorm(solver) / norm;
    r.converged = status == SUNLS_SUCCESS;
    return r;
}

template class ImplicitViscosity<2>;
template class ImplicitViscosity<3>;

} // namespace sluice::solvers
