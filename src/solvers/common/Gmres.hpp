// SPDX-License-Identifier: Apache-2.0
#pragma once
// Gmres: SUNDIALS' restarted GMRES (SUNLinSol_SPGMR, right-preconditioned) on a vector of doubles
// held by the caller, with the operator and the preconditioner as functions. Its dot products
// are summed in a fixed order (core/Parallel.hpp), so that the iterations, and so a restarted
// run, do not depend on thread timing. Over the ranks of a parallel run the vectors are
// SUNDIALS' MPI vectors of each rank's rows, summed over the ranks in rank order. Used by the
// IISPH pressure projection of periodic boxes (iisph/projectPressure.hpp).

#include <cstddef>
#include <functional>
#include <vector>

struct _SUNContext;
struct _generic_N_Vector;
struct _generic_SUNLinearSolver;

namespace sluice::parallel {
class Communicator;
}

namespace sluice::solvers {

class Gmres {
public:
    /// z = A v, and z = M^-1 r (M ~ A), both over the rows.
    using Apply = std::function<void(const double* v, double* z)>;

    /// ranks: the ranks a parallel run's system spans (each holding its rows), or null.
    explicit Gmres(int maxIterations, const parallel::Communicator* ranks = nullptr);
    ~Gmres();
    Gmres(const Gmres&) = delete;
    Gmres& operator=(const Gmres&) = delete;

    struct Result {
        int iterations = 0;
        double residual = 0.0; ///< ||b - A x||_2 at the end
        bool converged = false;
    };

    /// Solves A x = b over the first `rows` entries of x and b, from the x given, until
    /// ||b - A x||_2 <= tolerance (over every rank's rows) or maxIterations.
    Result solve(std::vector<double>& x, std::vector<double>& b, std::size_t rows, const Apply& A,
                 const Apply& preconditioner, double tolerance);

private:
    void resize(std::size_t n);
    void destroy();
    static int applyOperator(void* self, _generic_N_Vector* v, _generic_N_Vector* z);
    static int applyPreconditioner(void* self, _generic_N_Vector* r, _generic_N_Vector* z,
                                   double tol, int type);

    int maxIterations_;
    const parallel::Communicator* ranks_;
    std::size_t size_ = 0;
    const Apply* A_ = nullptr;
    const Apply* preconditioner_ = nullptr;
    _SUNContext* context_ = nullptr;
    _generic_N_Vector* x_ = nullptr;
    _generic_N_Vector* b_ = nullptr;
    _generic_SUNLinearSolver* solver_ = nullptr;
    std::vector<_generic_N_Vector*> vectors_; ///< x_, b_
    std::vector<_generic_N_Vector*> local_;   ///< over the ranks: the MPI vectors' local parts
};

} // namespace sluice::solvers
