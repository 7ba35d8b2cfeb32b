// SPDX-License-Identifier: Apache-2.0
#pragma once
// Laminar viscosity of Morris, Fox & Zhu (1997), seed Eq. 3-19 (doc/theory.md §6.2):
//
//   a^v_a = sum_b m_b (mu_a + mu_b) / (rho_a rho_b) (r_ab . grad_a W_ab) / (r_ab^2 + eta^2) v_ab
//                                                                                   [m/s^2]
//
// mu dynamic viscosity [Pa s], r_ab = r_a - r_b, v_ab = v_a - v_b, eta^2 = minimumDistanceFactor
// dx^2 (Eq. 3-21). Since r . grad W <= 0, every pair pulls v_a towards v_b. Walls enter with
// their no-slip velocity (the wall treatment's viscousVelocity). The lattice sum reproduces
// nu lap v to about 4 % at h/dx = 1.3 (doc/theory.md §6.2).
//
// With latticeCorrection: true (the default), mu is divided by latticeMoment, the operator's second
// moment on the square lattice of the case, -sum_b dx^d x_b^2 F(r_b) r_b^2 / (r_b^2 + eta^2)
// (1 for the exact Laplacian; grad W = F(r) r), as IISPH divides the density by the lattice
// kernel sum. Wendland C2: 0.9918 at h/dx 1.5 with eta^2 = 0.01 dx^2, 0.9973 with 1e-4 dx^2,
// 0.9956 at h/dx 2: a viscous decay that slow at any resolution. In the IISPH Taylor-Green vortex
// (h/dx 1.5, eta^2 = 1e-4 dx^2) the energy error at t = 2 L/U went from -3.56 / -0.55 / +1.26 %
// at L/dx 25 / 50 / 100 to -4.55 / -1.52 / +0.36 % (falling with resolution). At the default
// h/dx 1.39 the moment is 0.983: without it a start-up Poiseuille flow with every default was
// 2.25 / 1.93 % fast when steady at L/dx 20 / 40 (order 0.23), with it 0.57 / 0.20 % (order 1.53;
// validation test Poiseuille.EveryDefaultMeetsTheTolerancesAndConvergesInBothSolvers).
//
// Example specification (system/sphDict):
//   viscosity:
//     model: morris
//     minimumDistanceFactor: 0.01
//     latticeCorrection: true   # the default: mu / latticeMoment (see above); false: Eq. 3-19
//     solution: explicit        # or implicit (Eq. 3-22, solvers/common/ImplicitViscosity.hpp)
//     implicit: {tolerance: 1.0e-6, maxIterations: 200}
//
// Reference: J.P. Morris, P.J. Fox, Y. Zhu (1997), Modeling low Reynolds number incompressible
// flows using SPH, J. Comput. Phys. 136:214-226.

#include "core/Dictionary.hpp"
#include "core/Strings.hpp"
#include "kernels/LatticeSum.hpp"
#include "models/viscosity/ViscosityContext.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace sluice::models {

class MorrisViscosity {
public:
    static constexpr const char* name = "morris";
    static constexpr bool linear = true; ///< in v_ab: the implicit solve can take it
    static std::vector<std::string> keys() { return {"latticeCorrection"}; }

    template <int Dim, class Kernel>
    static MorrisViscosity fromDict(const core::Dictionary& d, const ViscosityContext& c,
                                    const Kernel& W) {
        MorrisViscosity model(c.mu, c.eta2, 0.0);
        model.nu_ = c.nu;
        if (d.getOr<bool>("latticeCorrection", true)) {
            model.moment_ = latticeMoment<Dim>(W, c.dx, c.eta2);
            model.twoMu_ /= model.moment_;
            model.nu_ /= model.moment_;
        }
        return model;
    }

    /// The second moment of the pair term on the lattice of spacing dx (see above) [-].
    template <int Dim, class Kernel>
    static double latticeMoment(const Kernel& W, double dx, double eta2) {
        return std::pow(dx, Dim) *
               kernels::latticeSum<Dim>(W.supportRadius(), dx, [&](int i, int n) {
                   const double r2 = dx * dx * double(n);
                   return n > 0 ? -dx * dx * i * i * W.F(std::sqrt(r2)) * r2 / (r2 + eta2) : 0.0;
               });
    }

    /// @param mu  dynamic viscosity [Pa s] (one fluid: mu_a = mu_b)
    /// @param eta2  eta^2 of Eq. 3-21 [m^2]
    MorrisViscosity(double mu, double eta2, double /*clearyFactor*/)
        : twoMu_(2.0 * mu)
        , eta2_(eta2) {}

    template <class Vec>
    Vec pair(double mb, double rhoa, double rhob, const Vec& rab, double r2, const Vec& vab,
             const Vec& gradW) const {
        // One division per pair: the pair loops wait on the divider (bench/README.md).
        return (mb * twoMu_ * rab.dot(gradW) / (rhoa * rhob * (r2 + eta2_))) * vab;
    }

    // The pair term is linear in v_ab: pair = apply(coefficient, r_ab, v_ab), the form the
    // implicit solve (Eq. 3-22) applies once per conjugate-gradient iteration. F is the kernel
    // gradient factor, grad_a W_ab = F r_ab (F <= 0).
    double coefficient(double mb, double rhoa, double rhob, double r2, double F) const {
        return mb * twoMu_ / (rhoa * rhob) * F * r2 / (r2 + eta2_);
    }
    template <class Vec>
    static Vec apply(double c, const Vec& /*rab*/, const Vec& vab) {
        return c * vab;
    }
    /// d pair / d v_a, the pair's share of the block-Jacobi preconditioner.
    template <class Mat, class Vec>
    static Mat block(double c, const Vec& /*rab*/) {
        return c * Mat::Identity();
    }

    /// The operator is nu lap v itself: stiffness 1 in explicitViscousStep.
    double explicitStepLimit(double h) const { return explicitViscousStep(h, nu_, 1.0); }

    std::string describe() const {
        return std::string(name) + " (nu = " + core::formatNumber(nu_) + " m^2/s" +
               (moment_ != 1.0 ? ", lattice correction: mu / " + core::formatNumber(moment_)
                               : std::string()) +
               ")";
    }

private:
    double twoMu_;
    double eta2_;
    double nu_ = 0.0;     ///< kinematic viscosity, corrected [m^2/s]
    double moment_ = 1.0; ///< latticeMoment with latticeCorrection, else 1
};

} // namespace sluice::models
