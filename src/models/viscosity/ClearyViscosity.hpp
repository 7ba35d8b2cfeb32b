// SPDX-License-Identifier: Apache-2.0
#pragma once
// Viscosity of Cleary (1998), seed Eq. 3-20 (doc/theory.md §6.3), the form that also carries
// turbulent and multi-fluid flows:
//
//   a^v_a = sum_b m_b xi / (rho_a rho_b) 4 mu_a mu_b / (mu_a + mu_b)
//                 (v_ab . r_ab) / (r_ab^2 + eta^2) grad_a W_ab                      [m/s^2]
//
// xi = clearyFactor, eta^2 = minimumDistanceFactor dx^2 (Eq. 3-21). For one fluid
// 4 mu_a mu_b / (mu_a + mu_b) = 2 mu. A Taylor expansion gives xi = d + 2 (4 in 2D, 5 in 3D) in
// the continuum limit; on a lattice at h/dx = 1.3 the effective value is about 5.0 in 2D and
// 5.8 in 3D (doc/theory.md §6.3). Defaults (defaultFactor), calibrated against
// Poiseuille flow at h/dx = 1.3 (tests/validation/test_wcsphPoiseuille.cpp): 4.963 in 2D
// (Cleary's value; steady profile within 0.3 % of u_max) and 5.8 in 3D (4.963 left it 17 %
// fast). At larger h/dx the right value falls towards d + 2 (about 4.2 in 2D at h/dx = 2).
//
// Example specification (system/sphDict):
//   viscosity:
//     model: cleary
//     clearyFactor: 4.963       # default: 4.963 in 2D, 5.8 in 3D (a warning away from
//                               # wendlandC2 at h/dx 1.3, where it was calibrated)
//     minimumDistanceFactor: 0.01
//     solution: explicit        # or implicit (Eq. 3-22, solvers/common/ImplicitViscosity.hpp)
//
// Reference: P.W. Cleary (1998), Modelling confined multi-material heat and mass flows using
// SPH, Appl. Math. Modelling 22:981-993.

#include "core/Dictionary.hpp"
#include "core/Log.hpp"
#include "core/Strings.hpp"
#include "models/viscosity/ViscosityContext.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace sluice::models {

class ClearyViscosity {
public:
    static constexpr const char* name = "cleary";
    static constexpr bool linear = true; ///< in v_ab: the implicit solve can take it
    static std::vector<std::string> keys() { return {"clearyFactor"}; }

    /// The default xi at h/dx = 1.3: 4.963 in 2D (Cleary 1998), 5.8 in 3D (calibrated with the
    /// 3D Poiseuille flow: 4.963 left the profile 17 % fast, 5.8 within 0.8 %).
    static double defaultFactor(int dimensions) { return dimensions == 3 ? 5.8 : 4.963; }

    template <int Dim, class Kernel>
    static ClearyViscosity fromDict(const core::Dictionary& d, const ViscosityContext& c,
                                    const Kernel&) {
        if (!d.has("clearyFactor") &&
            (std::string(Kernel::name) != "wendlandC2" || std::abs(c.h / c.dx - 1.3) > 0.05)) {
            core::warning(d.file() + ":" + std::to_string(d.line()) +
                          ": viscosity model cleary: the default clearyFactor " +
                          core::formatNumber(defaultFactor(Dim)) +
                          " is calibrated for wendlandC2 at smoothingLengthRatio 1.3; with " +
                          Kernel::name + " at " + core::formatNumber(c.h / c.dx) +
                          " calibrate clearyFactor for the case (it tends to d + 2 = " +
                          std::to_string(Dim + 2) + " as h/dx grows; doc/theory.md §6.3)");
        }
        const double xi =
            d.getOr<double>("clearyFactor", defaultFactor(Dim), core::positive<double>());
        ClearyViscosity model(c.mu, c.eta2, xi);
        model.nu_ = c.nu;
        model.xi_ = xi;
        model.stiffness_ = 3.0 * xi / (Dim + 2.0);
        return model;
    }

    /// @param mu  dynamic viscosity [Pa s]; @param eta2 [m^2]; @param xi  clearyFactor
    ClearyViscosity(double mu, double eta2, double xi)
        : coefficient_(xi * 2.0 * mu)
        , eta2_(eta2) {}

    template <class Vec>
    Vec pair(double mb, double rhoa, double rhob, const Vec& rab, double r2, const Vec& vab,
             const Vec& gradW) const {
        // One division per pair: the pair loops wait on the divider (bench/README.md).
        return (mb * coefficient_ * vab.dot(rab) / (rhoa * rhob * (r2 + eta2_))) * gradW;
    }

    // The pair term is linear in v_ab: pair = apply(coefficient, r_ab, v_ab), the form the
    // implicit solve (Eq. 3-22) applies once per conjugate-gradient iteration. F is the kernel
    // gradient factor, grad_a W_ab = F r_ab (F <= 0).
    double coefficient(double mb, double rhoa, double rhob, double r2, double F) const {
        return mb * coefficient_ / (rhoa * rhob) * F / (r2 + eta2_);
    }
    template <class Vec>
    static Vec apply(double c, const Vec& rab, const Vec& vab) {
        return (c * vab.dot(rab)) * rab;
    }
    /// d pair / d v_a = c r_ab r_ab^T, the pair's share of the block-Jacobi preconditioner.
    template <class Mat, class Vec>
    static Mat block(double c, const Vec& rab) {
        return c * rab * rab.transpose();
    }

    /// The operator is xi nu / (d + 2) [lap v + 2 grad div v]: on a compression mode it is
    /// 3 xi / (d + 2) times nu lap v, so the explicit step 0.125 h^2 / nu shrinks by that factor
    /// (3.7 in 2D with xi = 4.963; without it the Poiseuille test blows up).
    double explicitStepLimit(double h) const { return explicitViscousStep(h, nu_, stiffness_); }

    std::string describe() const {
        return std::string(name) + " (nu = " + core::formatNumber(nu_) + " m^2/s, clearyFactor " +
               core::formatNumber(xi_) + ")";
    }

private:
    double coefficient_;
    double eta2_;
    double nu_ = 0.0;        ///< kinematic viscosity [m^2/s]
    double xi_ = 0.0;        ///< clearyFactor
    double stiffness_ = 1.0; ///< 3 xi / (d + 2)
};

} // namespace sluice::models
