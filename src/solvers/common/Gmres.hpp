// SPDX-License-Identifier: Apache-2.0
#pragma once
// Gmres: SUNDIALS' restarted GMRES (SUNLinSol_SPGMR, right-preconditioned) on a vector of doubles
// held by the caller, with the operator and the preconditioner as functions. Its dot products
// are summed in a fixed order (core/Parallel.hpp), so that the iterations, and so a restarted
// run, do not depend on thread timing. Used by the IISPH pressure solve of closed domains
// (iisph/pressureSolve.hpp).

#include <functional>
#include <vector>

struct _SUNContext;
struct _generic_N_Vector;
struct _generic_SUNLinearSolver;

namespace sluice::solvers {

class Gmres {
public:
    /// z = A v, and z = M^-1 r (M ~ A), both over `size` entries.
    using Apply = std::function<void(const double* v, double* z)>;

    explicit Gmres(int maxIterations);
    ~Gmres();
    Gmres(const Gmres&) = delete;
    Gmres& operator=(const Gmres&) = delete;

    struct Result {
        int iterations = 0;
        double residual = 0.0; ///< ||b - A x||_2 at the end
        bool converged = false;
    };

    /// Solves A x = b from the x given, until ||b - A x||_2 <= tolerance or maxIterations.
    Result solve(std::vector<double>& x, std::vector<double>& b, const Apply& A,
                 const Apply& preconditioner, double tolerance);

private:
    void resize(std::size_t n);
    static int applyOperator(void* self, _generic_N_Vector* v, _generic_N_Vector* z);
    static int applyPreconditioner(void* self, _generic_N_Vector* r, _generic_N_Vector* z,
                                   double tol, int type);

    int maxIterations_;
    std::size_t size_ = 0;
    const Apply* A_ = nullptr;
    const Apply* preconditioner_ = nullptr;
    _SUNContext* context_ = nullptr;
    _generic_N_Vector* x_ = nullptr;
    _generic_N_Vector* b_ = nullptr;
    _generic_SUNLinearSolver* solver_ = nullptr;
};

} // namespace sluice::solvers
