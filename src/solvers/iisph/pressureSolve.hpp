#pragma once
// IISPH procedure "pressure solve" (Ihmsen et al. 2014, Algorithm 2; formulation §5 steps 7
// and 8): the relaxed Jacobi iteration for the pressures that bring every fluid particle to the
// rest density. The system is
//
//   (A p)_i = dt^2 / sigma sum_b m_b (a^p_i - a^p_b) . grad W_ib  =  rho0 - rho*_i
//
// where a^p is the pressure acceleration of p (pressureAcceleration.hpp; a^p = 0 on walls, whose
// pressure extrapolateWallPressure.hpp sets from the fluid's before each sweep): the
// density change the pressures cause within the step. Ihmsen et al. write (A p)_i as
// a_ii p_i + S_i with the displacements d_ij; computing a^p first gives the same sums with two
// neighbour loops per sweep and no d_ij to store. A sweep is
//
//   p_i <- max(0, p_i + omega / a_ii (rho0 - rho*_i - (A p)_i))
//
// (the same as (1 - omega) p_i + omega / a_ii (rho0 - rho*_i - S_i)). It starts from half the
// last step's pressure and stops when the mean relative density error of the particles under
// pressure or compressed (divided by all fluid particles) is at most maxDensityError after at
// least minIterations, or after maxIterations. The clamp at zero is the free surface. The
// error counts |rho - rho0|: a signed sum let compressed and expanded particles cancel.
//
// Example specification (system/sphDict):
//   pressureSolver:
//     relaxation: 0.5
//     maxDensityError: 0.001
//     minIterations: 2
//     maxIterations: 100

#include "solvers/iisph/IisphFields.hpp"
#include "solvers/iisph/extrapolateWallPressure.hpp"
#include "solvers/iisph/pressureAcceleration.hpp"

#include <cmath>

namespace sluice::iisph {

struct PressureSolveSettings {
    double relaxation = 0.5;
    double maxDensityError = 0.001;
    int minIterations = 2;
    int maxIterations = 100;
};

struct PressureSolveResult {
    int iterations = 0;
    double densityError = 0.0; ///< mean relative density error of the last sweep [-]
};

template <int Dim, class Kernel>
PressureSolveResult
pressureSolve(particles::ParticleSet<Dim>& set, const particles::NeighbourSearch<Dim>& search,
              const Kernel& W, double dt, double sigma, double rho0,
              const Eigen::Matrix<double, Dim, 1>& gravity, std::size_t fluidCount,
              const PressureSolveSettings& s, IisphFields<Dim>& f) {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    const auto n = static_cast<std::ptrdiff_t>(set.size());
    const double dt2 = dt * dt;
    auto& p = set.pressure;
    const double warmStart = 0.5; // Ihmsen et al. 2014, Sec. 3.3
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        p[i] = set.kindOf(i) == particles::Kind::fluid ? warmStart * p[i] : 0.0;
    }
    PressureSolveResult result;
    for (int l = 0; l < s.maxIterations; ++l) {
        extrapolateWallPressure(set, search, W, gravity, p);
        pressureAcceleration(set, search, W, p, f.pressureAcceleration);
        double errorSum = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : errorSum)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            if (set.kindOf(i) != particles::Kind::fluid) {
                continue;
            }
            const Vec ai = f.pressureAcceleration[i];
            double Ap = 0.0;
            for (const auto b : search.neighbours(i)) {
                const Vec rib = search.separation(set.position[i], set.position[b]);
                Ap += set.mass[b] * (ai - f.pressureAcceleration[b]).dot(W.F(rib.norm()) * rib);
            }
            Ap *= dt2 / sigma;
            const double aii = f.aii[i];
            const double residual = rho0 - f.advectedDensity[i] - Ap;
            // a_ii < 0 wherever a particle has neighbours; an isolated one takes no pressure.
            f.nextPressure[i] =
                aii < 0.0 ? std::max(0.0, p[i] + s.relaxation / aii * residual) : 0.0;
            f.estimatedDensity[i] = f.advectedDensity[i] + Ap;
            if (p[i] > 0.0 || f.estimatedDensity[i] > rho0) {
                errorSum += std::abs(f.estimatedDensity[i] - rho0);
            }
        }
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            if (set.kindOf(i) == particles::Kind::fluid) {
                p[i] = f.nextPressure[i];
            }
        }
        result.iterations = l + 1;
        result.densityError = errorSum / (static_cast<double>(fluidCount) * rho0);
        if (result.iterations >= s.minIterations && result.densityError <= s.maxDensityError) {
            break;
        }
    }
    return result;
}

} // namespace sluice::iisph
