// SPDX-License-Identifier: Apache-2.0
#pragma once
// Particle shifting of Sun, Colagrossi, Marrone, Antuono & Zhang (2017), the position
// correction of delta+-SPH (doc/theory.md §9: the seed prefers position correction to the tensile
// correction). After each step every fluid particle moves by
//
//   dr_a = -C Ma (2h)^2 sum_b [1 + R (W_ab / W(dx))^n] grad_a W_ab V_b,   V_b = m_b / rho_b,
//
// Ma = U_max / c0, R = 0.2, n = 4 (Sun et al., whose C is their CFL number), which
// pushes particles from crowded places towards sparse ones and so keeps the distribution
// regular where the flow shears and stretches it. Wall particles take part in the sums, so a
// particle next to a wall is not pulled into it. A free surface would be smeared out by the same
// push, so it is detected with the smallest eigenvalue lambda_a of
//
//   L_a = -sum_b V_b grad_a W_ab (x) r_ab        (1 inside the fluid, about 1/2 on a surface):
//
// lambda_a < surfaceThreshold (0.55): a surface particle, not shifted; lambda_a <
// nearSurfaceThreshold (0.9): the component of dr_a along the surface normal n_a =
// -sum_b V_b grad_a W_ab / |...| (pointing out of the fluid) is removed, so the particle slides
// along the surface. A shift is capped at 0.1 dx, and C Ma at 0.1: on a jittered periodic
// lattice (Wendland C2, h/dx 1.3 and 2) 100 shifts made the kernel-sum spread fall at C Ma 0.05
// and 0.1 and grow from 0.2 (the diffusion the shift is becomes unstable; at h/dx 2 the spread
// went from 5e-4 to 2e-2). IISPH has no sound speed: its Ma is U_max dt / (2h), the step's largest
// displacement over the kernel's reach (0.2 at the velocity-CFL step 0.4 h / U_max, so IISPH
// shifts at the cap whenever the CFL sets its step). C = `coefficient`, default 1: with C Ma taken
// as U_max dt / h of our step (Courant 0.25, a quarter of that), the Taylor-Green vortex at
// Re 100 (L/dx 50, h/dx 2) lost 21 % of its kinetic energy by t = L/U; with C = 1, +0.6 %.
//
// Example specification (system/sphDict):
//   particleShifting:
//     model: sun                  # or none (the default)
//     coefficient: 1              # C
//     surfaceThreshold: 0.55
//     nearSurfaceThreshold: 0.9
//
// Reference: P.N. Sun, A. Colagrossi, S. Marrone, A.M. Zhang (2017), The delta-plus-SPH model:
// simple procedures for a further improvement of the SPH scheme, Comput. Methods Appl. Mech.
// Engrg. 315:25-49.

#include "core/Dictionary.hpp"
#include "core/Strings.hpp"
#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace sluice::models {

/// The arrays a shift works in: the shifts, and V_b = m_b / rho_b of every particle (formed once
/// per shift, not once per pair).
template <int Dim>
struct ShiftScratch {
    std::vector<Eigen::Matrix<double, Dim, 1>> shift;
    std::vector<double> volume;
};

class SunParticleShifting {
public:
    static constexpr const char* name = "sun";
    /// The largest C Ma the shift takes (see above: from 0.2 it made a lattice less regular).
    static constexpr double largestStableMach = 0.1;

    struct Settings {
        double coefficient = 1.0;
        double surfaceThreshold = 0.55;
        double nearSurfaceThreshold = 0.9;
    };

    static std::vector<std::string> keys() {
        return {"coefficient", "surfaceThreshold", "nearSurfaceThreshold"};
    }

    /// Reads its keys of `particleShifting:`.
    static SunParticleShifting fromDict(const core::Dictionary& d) {
        Settings s;
        s.coefficient = d.getOr<double>("coefficient", s.coefficient, core::positive<double>());
        s.surfaceThreshold =
            d.getOr<double>("surfaceThreshold", s.surfaceThreshold, core::inOpenRange(0.0, 1.0));
        s.nearSurfaceThreshold = d.getOr<double>("nearSurfaceThreshold", s.nearSurfaceThreshold,
                                                 core::inOpenRange(0.0, 1.0));
        if (s.nearSurfaceThreshold < s.surfaceThreshold) {
            d.failWith("nearSurfaceThreshold", "expected at least surfaceThreshold " +
                                                   core::formatNumber(s.surfaceThreshold) +
                                                   ", found " +
                                                   core::formatNumber(s.nearSurfaceThreshold));
        }
        return SunParticleShifting(s);
    }

    explicit SunParticleShifting(Settings s)
        : settings_(s) {}

    /// C of the shift.
    double coefficient() const { return settings_.coefficient; }

    /// What one shift did: the largest shift [m], and how many particles counted as surface
    /// (not shifted) and near-surface (shifted along the surface).
    struct Result {
        double largestShift = 0.0;
        long surface = 0;
        long nearSurface = 0;
    };

    /// Moves the fluid particles of `set` by dr (Eq. above). The neighbour lists of `search`
    /// must be those of the current positions; Mach number U_max / c0 (WCSPH) or
    /// U_max dt / (2h) (IISPH).
    template <int Dim, class Kernel>
    Result shift(particles::ParticleSet<Dim>& set, const particles::NeighbourSearch<Dim>& search,
                 const Kernel& W, double dx, double mach, ShiftScratch<Dim>& scratch) const {
        using Vec = Eigen::Matrix<double, Dim, 1>;
        using Mat = Eigen::Matrix<double, Dim, Dim>;
        const auto n = static_cast<std::ptrdiff_t>(set.size());
        auto& shift = scratch.shift;
        auto& V = scratch.volume;
        shift.assign(set.size(), Vec::Zero());
        V.resize(set.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t b = 0; b < n; ++b) {
            V[b] = set.mass[b] / set.density[b];
        }
        const double factor =
            -std::min(settings_.coefficient * mach, largestStableMach) * 4.0 * W.h() * W.h();
        const double Wdx = W.W(dx);
        const double cap = 0.1 * dx;
        Result r;
        double largest = 0.0;
        long surface = 0, near = 0;
#pragma omp parallel for schedule(static) reduction(max : largest) reduction(+ : surface, near)
        for (std::ptrdiff_t a = 0; a < n; ++a) {
            if (set.kindOf(a) != particles::Kind::fluid) {
                continue;
            }
            Vec sum = Vec::Zero();
            Vec colourGradient = Vec::Zero();
            Mat L = Mat::Zero();
            for (const auto b : search.neighbours(a)) {
                const Vec rab = search.separation(set.position[a], set.position[b]);
                const double rr = rab.norm();
                const Vec gradW = W.F(rr) * rab;
                const double Vb = V[b];
                const double ratio = W.W(rr) / Wdx;
                sum += (1.0 + 0.2 * ratio * ratio * ratio * ratio) * Vb * gradW;
                colourGradient += Vb * gradW;
                L -= Vb * gradW * rab.transpose();
            }
            const double lambda = Eigen::SelfAdjointEigenSolver<Mat>(0.5 * (L + L.transpose()))
                                      .eigenvalues()
                                      .minCoeff();
            Vec dr = factor * sum;
            if (lambda < settings_.surfaceThreshold) {
                ++surface;
                continue;
            }
            if (lambda < settings_.nearSurfaceThreshold && colourGradient.norm() > 0.0) {
                // grad C points into the fluid; remove the shift's component along it.
                const Vec normal = colourGradient.normalized();
                dr -= dr.dot(normal) * normal;
                ++near;
            }
            const double length = dr.norm();
            if (length > cap) {
                dr *= cap / length;
            }
            shift[a] = dr;
            largest = std::max(largest, std::min(length, cap));
        }
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t a = 0; a < n; ++a) {
            set.position[a] += shift[a];
        }
        r.largestShift = largest;
        r.surface = surface;
        r.nearSurface = near;
        return r;
    }

private:
    Settings settings_;
};

} // namespace sluice::models
