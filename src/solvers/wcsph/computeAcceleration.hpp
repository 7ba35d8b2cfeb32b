// SPDX-License-Identifier: Apache-2.0
#pragma once
// The acceleration of every fluid particle, the momentum equation 3-11:
//
//   dv_a/dt = -sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2 + R_ab f_ab^n) grad_a W_ab         (3-13)
//             + a^v_a (Morris 3-19 or Cleary 3-20, guard 3-21) + g
//
// P absolute pressure (gauge + backgroundPressure), R_ab f_ab^n the tensile correction
// (3-14..3-18). Walls enter with the density and pressure their WallTreatment gave them and
// with their no-slip viscousVelocity. The viscosity model is a template parameter, so it inlines
// here; each particle writes only its own acceleration: no atomics. Returns the largest viscous
// rate max |v_ab . r_ab| / (r_ab^2 + eta^2) over fluid pairs [1/s] for the time step.

#include "models/corrections/ParticleShifting.hpp"
#include "models/pressure/MonaghanTensileCorrection.hpp"
#include "models/pressure/SymmetricPressureGradient.hpp"
#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"
#include "solvers/common/ImplicitViscosity.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sluice::wcsph {

template <int Dim>
struct AccelerationInputs {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    const particles::ParticleSet<Dim>& set;
    const particles::NeighbourSearch<Dim>& search;
    const std::vector<Vec>& viscousVelocity; ///< fluid: velocity; walls: no-slip velocity
    const std::vector<double>& pOverRho2;    ///< P / rho^2, P absolute [Pa m^6/kg^2]
    const std::vector<double>& tensileR;     ///< R_a of Eq. 3-17 (empty when the correction is off)
    double eta2;                             ///< [m^2]
    models::SymmetricPressureGradient pressureGradient; ///< Eq. 3-13 with its lattice scale

    /// R_a, 0 when the tensile correction is off.
    double tensileOf(std::size_t a) const { return tensileR.empty() ? 0.0 : tensileR[a]; }
};

/// r_ab = x_a - x_b, its length and grad_a W_ab: what every term of a pair needs.
template <int Dim>
struct PairGeometry {
    Eigen::Matrix<double, Dim, 1> rab;
    double r2;
    double r;
    double F; ///< F(r), grad_a W_ab = F r_ab
    Eigen::Matrix<double, Dim, 1> gradW;
};

template <int Dim, class Kernel>
inline PairGeometry<Dim> pairGeometry(const particles::NeighbourSearch<Dim>& search,
                                      const Kernel& W, const Eigen::Matrix<double, Dim, 1>& xa,
                                      const Eigen::Matrix<double, Dim, 1>& xb) {
    PairGeometry<Dim> g;
    g.rab = search.separation(xa, xb);
    g.r2 = g.rab.squaredNorm();
    g.r = std::sqrt(g.r2);
    g.F = W.F(g.r);
    g.gradW = g.F * g.rab;
    return g;
}

/// The two parts of neighbour b's term in dv_a/dt, and its viscous rate.
template <int Dim>
struct PairTerms {
    Eigen::Matrix<double, Dim, 1> pressure; ///< Eq. 3-13 with the tensile term [m/s^2]
    Eigen::Matrix<double, Dim, 1> viscous;  ///< the viscosity model's pair term [m/s^2]
    double rate;                            ///< |v_ab . r_ab| / (r_ab^2 + eta^2) [1/s]
};

/// Neighbour b's term in dv_a/dt, for fluid particle a with viscous velocity va, density rhoa,
/// P_a / rho_a^2 = pa and R_a = Ra, at the pair's geometry g.
template <int Dim, class Kernel, class Viscosity>
inline PairTerms<Dim> pairTerms(const AccelerationInputs<Dim>& in, const Kernel& W,
                                const Viscosity& viscosity,
                                const models::MonaghanTensileCorrection& tensile, bool withTensile,
                                const PairGeometry<Dim>& g, const Eigen::Matrix<double, Dim, 1>& va,
                                double rhoa, double pa, double Ra, std::size_t b) {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    const auto& set = in.set;
    const double mb = set.mass[b];
    const double tension = withTensile ? tensile.pairTerm(Ra, in.tensileR[b], W.W(g.r)) : 0.0;
    const Vec vab = va - in.viscousVelocity[b];
    return {in.pressureGradient.pair(mb, pa, in.pOverRho2[b], tension, g.gradW),
            viscosity.pair(mb, rhoa, set.density[b], g.rab, g.r2, vab, g.gradW),
            std::abs(vab.dot(g.rab)) / (g.r2 + in.eta2)};
}

/// The same for fluid particle a at xa: what computeAcceleration sums over b, and what the
/// forces function object sums over a wall's particles.
template <int Dim, class Kernel, class Viscosity>
PairTerms<Dim>
pairTerms(const AccelerationInputs<Dim>& in, const Kernel& W, const Viscosity& viscosity,
          const models::MonaghanTensileCorrection& tensile, bool withTensile,
          const Eigen::Matrix<double, Dim, 1>& xa, const Eigen::Matrix<double, Dim, 1>& va,
          double rhoa, double pa, double Ra, std::size_t b) {
    return pairTerms(in, W, viscosity, tensile, withTensile,
                     pairGeometry(in.search, W, xa, in.set.position[b]), va, rhoa, pa, Ra, b);
}

/// dv_a/dt of every fluid particle, and with them, at these positions and densities, the
/// particle-shifting model's sums (its finish() per particle; models::NoShifting's are empty)
/// and the rows of an implicit viscous step (solvers::ImplicitRows; NoImplicitRows: none), so
/// that neither the shift nor the viscous solve after the kick needs a pair loop of its own.
template <int Dim, class Kernel, class Viscosity, class Shifting, class ImplicitRows>
double
computeAcceleration(const AccelerationInputs<Dim>& in, const Kernel& W, const Viscosity& viscosity,
                    const models::MonaghanTensileCorrection& tensile, const Shifting& shifting,
                    models::ShiftScratch<Dim>& shiftScratch, const ImplicitRows& implicitRows,
                    const Eigen::Matrix<double, Dim, 1>& gravity,
                    std::vector<Eigen::Matrix<double, Dim, 1>>& acceleration) {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    const auto& set = in.set;
    const auto n = static_cast<std::ptrdiff_t>(set.size());
    const bool withTensile = tensile.enabled();
    double maxRate = 0.0;
#pragma omp parallel for schedule(static) reduction(max : maxRate)
    for (std::ptrdiff_t a = 0; a < n; ++a) {
        if (set.kindOf(a) != particles::Kind::fluid) {
            acceleration[a] = Vec::Zero();
            continue;
        }
        const Vec xa = set.position[a];
        const Vec va = set.velocity[a];
        const double rhoa = set.density[a];
        const double pa = in.pOverRho2[a];
        const double Ra = in.tensileOf(a);
        Vec acc = gravity;
        typename Shifting::template Sums<Dim> shiftSums;
        auto row = implicitRows.begin(static_cast<std::size_t>(a));
        for (const auto b : in.search.neighbours(a)) {
            const auto nb = static_cast<std::size_t>(b);
            const auto g = pairGeometry(in.search, W, xa, set.position[nb]);
            const auto t =
                pairTerms(in, W, viscosity, tensile, withTensile, g, va, rhoa, pa, Ra, nb);
            acc += t.pressure;
            acc += t.viscous;
            maxRate = std::max(maxRate, t.rate);
            shifting.addPair(shiftSums, W, g.rab, g.r, g.gradW, shiftScratch, nb);
            implicitRows.addPair(row, rhoa, g.rab, g.r2, g.F, nb);
        }
        acceleration[a] = acc;
        shifting.finish(shiftSums, static_cast<std::size_t>(a), shiftScratch);
        implicitRows.finish(row, static_cast<std::size_t>(a));
    }
    return maxRate;
}

} // namespace sluice::wcsph
