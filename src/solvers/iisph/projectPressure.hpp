// SPDX-License-Identifier: Apache-2.0
#pragma once
// The pressure solve of iisphSolver for a fully periodic domain (pressureSolver.freeSurface:
// false), the projection of Cummins & Rudman (1999): a pressure Poisson equation
//
//   (L p)_i = dt^2 rho0 / sigma sum_b m_b 8 / (rho_i + rho_b)^2 (p_i - p_b) r_ib . grad W_ib
//             / (r_ib^2 + eta^2)                                                      [kg/m^3]
//           = rho0 - rho*_i - mean(rho0 - rho*),   rho*_i = rho0 + dt / sigma sum_b m_b
//             (v*_i - v*_b) . grad W_ib
//
// (the density change the pressures cause within the step, L p ~ dt^2 lap p, with the Laplacian
// of Morris et al. 1997, eta^2 = 0.01 h^2; the source is the divergence of the advected velocity
// v* of predictAdvection.hpp, rho^s = rho0 there), solved by SUNDIALS' GMRES (solvers/common/
// Gmres.hpp) preconditioned by L's diagonal, from the last step's pressure, until the residual is
// at most relativeTolerance times the source's; the mean pressure is then set to zero (L has the
// constants as its null space, and the zero-mean source keeps the system consistent: L's weights
// are symmetric). The velocity update is IISPH's own (integration.hpp, the symmetric pressure
// acceleration of Ihmsen et al. 2014, Eq. 8).
//
// Why not Ihmsen et al.'s system there: without a free surface nothing clamps the pressures, and
// the divergence of the pressure acceleration is a wide stencil that hardly feels pressure modes
// of two particle spacings. In the Taylor-Green vortex at L/dx 25 (Wendland C2, h/dx 1.5) the
// relaxed Jacobi sweeps left a density error of 0.1 % after 3000 sweeps and the vortex broke up,
// and GMRES on that system blew up by t = 0.11 L/U (0.17 with a divergence-free source). With the
// summation density in the source (rho^s = rho_i) on this compact Laplacian the disorder of the
// particles became pressure noise: the kinetic energy was 38 % short at t = 2 L/U.
//
// In a parallel run the rows are the owned particles': the means and the norms are summed over
// the ranks, GMRES runs on SUNDIALS' MPI vector, and each product with L first gives the ghosts
// their owners' entries of the iterate (RankExchange; updateVelocity refreshes the solution's).
//
// What it needs: the projection alone does not keep the particles in order (nothing in it pushes
// apart two particles that draw close), particle shifting does. In the Taylor-Green vortex at
// L/dx 100 (h/dx 1.5) the shift at its cap C Ma = 0.1 in every step, with steps of h / (15
// max|v|), kept the largest density error below 12 %; with half that shift, or steps of 0.13
// h / U, the vortex blew up at t = 0.13 L/U. The solver warns when the shift is below the cap.
//
// Example specification (system/sphDict):
//   pressureSolver:
//     freeSurface: false       # the domain is periodic in every direction, and has no walls
//     relativeTolerance: 1e-4
//     maxIterations: 100
//   particleShifting: {model: sun, coefficient: 3}
//   time: {courantNumber: 0.0667}

#include "core/Parallel.hpp"
#include "solvers/common/GhostedIterate.hpp"
#include "solvers/common/Gmres.hpp"
#include "solvers/iisph/IisphFields.hpp"
#include "solvers/iisph/PairKernels.hpp"
#include "solvers/iisph/pressureSolve.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sluice::iisph {

template <int Dim>
class PressureProjection {
public:
    /// ranks: the ranks of a parallel run, or null.
    PressureProjection(double relativeTolerance, int maxIterations, double h,
                       const parallel::Communicator* ranks = nullptr)
        : relativeTolerance_(relativeTolerance)
        , gmres_(maxIterations, ranks)
        , eta2_(0.01 * h * h) {}

    /// The pressures of the step into set.pressure (the last step's on entry); f.advectedDensity
    /// must be that of predictAdvection with rho^s = rho0.
    PressureSolveResult solve(particles::ParticleSet<Dim>& set,
                              const particles::NeighbourSearch<Dim>& search,
                              const PairKernels<Dim>& k, double dt, double sigma, double rho0,
                              const IisphFields<Dim>& f, const RankExchange<Dim>& ranks = {}) {
        const std::size_t rows = std::min(ranks.owned, set.size());
        const auto n = static_cast<std::ptrdiff_t>(rows);
        const double count = ranks.total(static_cast<double>(rows)); // over the ranks
        const double scale = dt * dt * rho0 / sigma;
        // The weights of L, w_ib = scale m_b 8 / (rho_i + rho_b)^2 r . grad W / (r^2 + eta^2),
        // once for the step, in the order of the pair kernels; and L's diagonal.
        weights_.resize(k.value.size());
        diagonal_.assign(set.size(), 0.0);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            const auto list = search.neighbours(i);
            const auto gradients = k.gradients(i);
            double* w = weights_.data() + search.listOffset(i);
            double sum = 0.0;
            for (std::size_t j = 0; j < list.size(); ++j) {
                const auto b = list[j];
                const auto r = search.separation(set.position[i], set.position[b]);
                const double rhoSum = set.density[i] + set.density[b];
                w[j] = scale * set.mass[b] * 8.0 / (rhoSum * rhoSum) * r.dot(gradients[j]) /
                       (r.squaredNorm() + eta2_);
                sum += w[j];
            }
            diagonal_[i] = sum;
        }
        const double meanSource = ranks.total(core::orderedSum(n, [&](std::ptrdiff_t i) {
            return rho0 - f.advectedDensity[i];
        })) / count;
        source_.resize(set.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            source_[i] = rho0 - f.advectedDensity[i] - meanSource;
        }
        const double sourceNorm = std::sqrt(ranks.total(
            core::orderedSum(n, [&](std::ptrdiff_t i) { return source_[i] * source_[i]; })));
        PressureSolveResult result;
        if (sourceNorm > 0.0) {
            const solvers::Gmres::Apply L = [&](const double* iterate, double* z) {
                const double* p = withGhosts(iterate, rows, set.size(), ranks);
#pragma omp parallel for schedule(static)
                for (std::ptrdiff_t i = 0; i < n; ++i) {
                    const auto list = search.neighbours(i);
                    const double* w = weights_.data() + search.listOffset(i);
                    double sum = 0.0;
                    for (std::size_t j = 0; j < list.size(); ++j) {
                        sum += w[j] * (p[i] - p[list[j]]);
                    }
                    z[i] = sum;
                }
            };
            const solvers::Gmres::Apply diagonal = [&](const double* r, double* z) {
#pragma omp parallel for schedule(static)
                for (std::ptrdiff_t i = 0; i < n; ++i) {
                    z[i] = diagonal_[i] < 0.0 ? r[i] / diagonal_[i] : r[i];
                }
            };
            const auto g = gmres_.solve(set.pressure, source_, rows, L, diagonal,
                                        relativeTolerance_ * sourceNorm);
            result.iterations = g.iterations;
            result.densityError = g.residual / (rho0 * std::sqrt(count));
            result.converged = g.converged;
        }
        const double meanPressure =
            ranks.total(core::orderedSum(n, [&](std::ptrdiff_t i) { return set.pressure[i]; })) /
            count;
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            set.pressure[i] -= meanPressure;
        }
        return result;
    }

private:
    /// The iterate over the rows with the ghosts' entries after them: itself in a serial run,
    /// otherwise a copy with the ghosts refreshed.
    const double* withGhosts(const double* iterate, std::size_t rows, std::size_t n,
                             const RankExchange<Dim>& ranks) {
        if (!ranks.refreshScalars) {
            return iterate;
        }
        return solvers::iterateWithGhosts(iterate, rows, n, iterate_, ranks.refreshScalars);
    }

    double relativeTolerance_;
    solvers::Gmres gmres_;
    double eta2_;
    std::vector<double> weights_, diagonal_, source_, iterate_;
};

} // namespace sluice::iisph
