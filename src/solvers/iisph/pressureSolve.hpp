// SPDX-License-Identifier: Apache-2.0
#pragma once
// IISPH procedure "pressure solve" (Ihmsen et al. 2014, Algorithm 2; doc/theory.md §10.3, steps 7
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
// (the same as (1 - omega) p_i + omega / a_ii (rho0 - rho*_i - S_i)). It starts from warmStart
// times the last step's pressure and stops when the mean relative density error of the particles
// under pressure or compressed (divided by all fluid particles) is at most maxDensityError after at
// least minIterations, or after maxIterations. The clamp at zero is the free surface. The
// error counts |rho - rho0|: a signed sum let compressed and expanded particles cancel.
//
// warmStart (default 0.5, Ihmsen et al. 2014, Sec. 3.3) is the fraction of the last step's pressure
// the solve starts from. The density error cannot see a pressure error that varies slowly in space
// (its Laplacian is small), so a solve that stops at maxDensityError keeps much of its first
// iterate. From half the last pressure at 0.1 %, a 2D tank at rest (Wendland C2 h/dx 1.39, dt 1 ms,
// 40 particles deep) falls a little in every step and bounces, up to 0.2 m/s; from all of it the
// tank stays below 0.008 m/s, but the dam break's pressure lags its flow
// (tutorials/wcsph/damBreak2D with iisph at a/dx 100: front 10.7 %, column 22 %, against 4.5 and
// 5.0 % from half; the carried pressure is too high: at 0.1 % the interior of
// tutorials/iisph/damBreak2D expands by 1.3 to 1.6 %, which the source max(rho, rho0) cannot see),
// and where no free surface anchors the pressure level its constant part drifts: the periodic
// Poiseuille channel (iisph cleary, L/dx 20) blew up by t = 0.11 s, the Stokes plate's error grew
// from 0.4 to 4.1 %. Solved to 1e-5 the two starts agree (front 3.97 %, column 4.6 to 5.1 %; 8 and
// 5 times the time of 0.1 %), but so solved the interior of tutorials/iisph/damBreak2D expands by
// 0.23 % (from half) to 0.48 % (3e-5 from all), against 0.13 % at 0.1 % from half: the source
// max(rho, rho0) (predictAdvection.hpp) never restores an expansion, and a looser solve hides it.
// Hence 0.5 and 0.1 % stay the defaults (doc/validation.md, tank at rest).
//
// omega: the sweep multiplies a pressure mode of wavevector k by 1 - omega mu(k), with mu the
// eigenvalue of D^-1 A, so it converges for omega < 2 / mu_max; on the lattice mu_max follows
// from the kernel (kernels::latticeJacobiSpectralRadius): Wendland C2 at h/dx 1.39 has
// 2 / mu_max = 0.69 in 2D and 0.40 in 3D, 0.48 in 2D at h/dx 1.7, which is why the paper's 0.5
// diverged in 3D and in 2D from h/dx 1.7. relaxation auto (the default) is min(0.5, 0.85 x
// 2 / mu_max): 0.5 in 2D, 0.34 in 3D at h/dx 1.39. Disordered particles may need less, so when
// the error grows to twice the smallest of the solve, omega is halved for the rest of it, and
// the solver starts the next solves from the reduced value (it says so in its log).
//
// chebyshev (default 0, off): the Chebyshev semi-iteration (Golub & Varga 1961; for position-
// based dynamics Wang 2015) over the sweep J: p^{l+1} = p^{l-1} + w_l (J(p^l) - p^{l-1}), with
// the weights of ChebyshevWeights below for error modes whose factors lie in [-rho, rho]. It
// takes the slowly converging modes (factors near 1) down faster than the plain sweep: in the 2D
// tank at rest solved to 1e-4 (TankAtRest.IisphSolvedToOneInTenThousand...) 10.7 sweeps a step
// instead of 39.7 for the same rest (0.0073 against 0.0074 m/s), in tutorials/iisph/damBreak2D to
// 0.2 s 8.6 instead of 27.6. Where a solve takes only a few sweeps it makes results worse (the
// cause is not measured): with the default 1e-3 the 2D tank moved at 0.77 m/s (0.196 without), and
// the 3D tank at 1e-4 (4.6 sweeps) at 0.053 m/s against 0.024 (doc/validation.md). It is for tight
// targets, where a solve takes many sweeps. A solve with it ends on p^l, the last iterate whose
// error it measured, not on the extrapolated p^{l+1}. The divergence guard below restarts the
// weights where a Chebyshev step made the iterate whose error grew. The sweep updates p in
// place: a row reads its own pressure and the accelerations formed before the sweep, nothing
// else.
//
// The first solve of a run from the case's initial state (not a restart) stops at a tenth of
// maxDensityError (initialSolveTolerance). Its first iterate is the case's initial pressure,
// which is far from the step's where the case releases the fluid, yet leaves a density error
// below the usual target, so the usual stop kept it: a dam break's front was 4.49 % off Martin
// & Moyce at a/dx 100 after two sweeps, 3.78 % with the first solve to 1e-4 (doc/theory.md
// §10.3, "The first solve").
//
// Example specification (system/sphDict):
//   pressureSolver:
//     relaxation: auto
//     maxDensityError: 0.001
//     minIterations: 2
//     maxIterations: 100
//     warmStart: 0.5
//     chebyshev: 0                # e.g. 0.97 with maxDensityError 1.0e-4

#include "core/Parallel.hpp"
#include "solvers/iisph/IisphFields.hpp"
#include "solvers/iisph/extrapolateWallPressure.hpp"
#include "solvers/iisph/pressureAcceleration.hpp"

#include <algorithm>
#include <cmath>

namespace sluice::iisph {

/// The first solve's maxDensityError over the others' (see above).
inline constexpr double initialSolveTolerance = 0.1;

struct PressureSolveSettings {
    double relaxation = 0.5;
    double maxDensityError = 0.001;
    int minIterations = 2;
    int maxIterations = 100;
    double warmStart = 1.0; ///< the first iterate is warmStart times the last step's pressure
    double chebyshev = 0.0; ///< rho of the Chebyshev semi-iteration; 0: the plain sweep
};

/// The weights w_l of the Chebyshev semi-iteration p^{l+1} = p^{l-1} + w_l (J(p^l) - p^{l-1})
/// over a sweep J whose error modes are multiplied by factors in [-rho, rho] (Golub & Varga
/// 1961): w_0 = 1, w_1 = 2 / (2 - rho^2), w_l = 4 / (4 - rho^2 w_{l-1}). With rho = 0 every
/// weight is 1: the plain sweep.
class ChebyshevWeights {
public:
    explicit ChebyshevWeights(double rho)
        : rho2_(rho * rho) {}
    double next() {
        w_ = count_ == 0 ? 1.0 : (count_ == 1 ? 2.0 / (2.0 - rho2_) : 4.0 / (4.0 - rho2_ * w_));
        ++count_;
        return w_;
    }
    void restart() { count_ = 0; } ///< the next weight is w_0 = 1 again

private:
    double rho2_;
    double w_ = 1.0;
    int count_ = 0;
};

struct PressureSolveResult {
    int iterations = 0;
    double densityError = 0.0; ///< mean relative density error of the last sweep [-]
    double relaxation = 0.0;   ///< the relaxation the sweeps ended with
    bool converged = true;     ///< reached its stopping test before maxIterations
};

template <int Dim>
PressureSolveResult
pressureSolve(particles::ParticleSet<Dim>& set, const particles::NeighbourSearch<Dim>& search,
              const PairKernels<Dim>& k, const WallExtrapolation& walls, double dt, double sigma,
              double rho0, std::size_t fluidCount, const PressureSolveSettings& s,
              IisphFields<Dim>& f, const RankExchange<Dim>& ranks = {}) {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    const auto n = static_cast<std::ptrdiff_t>(set.size());
    const double dt2 = dt * dt;
    auto& p = set.pressure;
    const double warmStart = s.warmStart;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        p[i] = set.kindOf(i) == particles::Kind::fluid ? warmStart * p[i] : 0.0;
    }
    // The iterate before p^l, for the Chebyshev step (nextPressure holds it: the sweep updates p
    // in place, since each row reads only its own pressure and the accelerations formed before).
    auto& before = f.nextPressure;
    std::copy(p.begin(), p.end(), before.begin());
    PressureSolveResult result;
    double omega = s.relaxation;
    ChebyshevWeights chebyshev(s.chebyshev);
    double madeBy = 1.0; // the weight that made p^l (1: the warm start or a plain sweep)
    double smallestError = 0.0;
    for (int l = 0; l < s.maxIterations; ++l) {
        extrapolateWallPressure(set, search, k, walls, p);
        ranks.refresh(p);
        pressureAcceleration(set, search, k, p, f);
        ranks.refresh(f.pressureAcceleration);
        // The sweep, and the error it leaves (summed in a fixed order: it decides when to stop;
        // in a parallel run over the owned particles, then over the ranks in their order).
        const auto rows = std::min(
            n, static_cast<std::ptrdiff_t>(std::min(ranks.owned, static_cast<std::size_t>(n))));
        const double w = chebyshev.next();
        const double errorSum = ranks.total(core::orderedSum(rows, [&](std::ptrdiff_t i) {
            if (set.kindOf(i) != particles::Kind::fluid) {
                return 0.0;
            }
            const Vec ai = f.pressureAcceleration[i];
            const auto list = search.neighbours(i);
            const auto gradients = k.gradients(i);
            double Ap = 0.0;
            for (std::size_t j = 0; j < list.size(); ++j) {
                const auto b = list[j];
                Ap += set.mass[b] * (ai - f.pressureAcceleration[b]).dot(gradients[j]);
            }
            Ap *= dt2 / sigma;
            const double aii = f.aii[i];
            const double residual = rho0 - f.advectedDensity[i] - Ap;
            // a_ii < 0 wherever a particle has neighbours; an isolated one takes no pressure.
            const double jacobi = aii < 0.0 ? std::max(0.0, p[i] + omega / aii * residual) : 0.0;
            const double estimatedDensity = f.advectedDensity[i] + Ap; // what p^l gives
            const double error =
                p[i] > 0.0 || estimatedDensity > rho0 ? std::abs(estimatedDensity - rho0) : 0.0;
            const double next =
                w == 1.0 ? jacobi : std::max(0.0, before[i] + w * (jacobi - before[i]));
            before[i] = p[i];
            p[i] = next;
            return error;
        }));
        ranks.refresh(p); // the walls' extrapolation reads the ghost fluid's new pressure
        result.iterations = l + 1;
        result.densityError = errorSum / (static_cast<double>(fluidCount) * rho0);
        // Divergence guard: an error (of p^l) grown to twice the smallest of this solve halves
        // omega. With the Chebyshev step the error may grow for a few sweeps and still converge:
        // where a Chebyshev step made p^l, growth restarts the weights (the next sweep plain,
        // then the steps again); omega is halved when a plain sweep made the iterate that grew.
        smallestError = l == 0 ? result.densityError : std::min(smallestError, result.densityError);
        if (result.densityError > 2.0 * smallestError) {
            if (madeBy != 1.0) {
                chebyshev.restart();
            } else if (omega > 0.05) {
                omega *= 0.5;
            }
            smallestError = result.densityError;
        }
        madeBy = w;
        if (result.iterations >= s.minIterations && result.densityError <= s.maxDensityError) {
            break;
        }
    }
    if (s.chebyshev > 0.0) {
        // p^{l+1} is an extrapolation (but for the one plain sweep after a restart) whose error
        // is not known yet: the solve ends on p^l, the last iterate whose error it measured (the
        // one that met the target where it converged).
        std::swap(p, before);
        ranks.refresh(p);
    }
    result.converged = result.densityError <= s.maxDensityError;
    result.relaxation = omega;
    return result;
}

} // namespace sluice::iisph
