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
// along the surface. Where such a particle has wall neighbours, a component of dr_a towards the
// walls, along g_a = sum_(b wall) V_b grad_a W_ab, is removed too: where the surface runs along a
// wall (a jet up a wall), n_a, to which the wall particles contribute, is nearly the wall's
// normal, and its tilt leaves a drift into the wall that nothing stops, since a shift does not
// change WCSPH's density and so the wall's pressure does not rise (the jet of
// tutorials/wcsph/damBreakImpact2D leaked through the far wall at t = 0.79 s; with this it runs
// to its end at H/dx 40, both solvers; at H/dx 80 WCSPH leaked in the bottom corner the surge
// runs into at 7.5 m/s, t = 0.605 s, until a change of rounding alone let it run to its end).
// Inside the fluid the shift keeps its wall component, both ways: removed there when it points
// into a wall, the particles drift away from the walls (the lid-driven cavity's centreline error
// rose from 2.2 % to 27 % of U); with no shift at all near walls the fluid the lid drives into a
// corner leaked through it. A shift is capped at 0.1 dx, and
// C Ma at 0.1: on a jittered periodic lattice (Wendland C2, h/dx 1.3 and 2) 100 shifts made the
// kernel-sum spread fall at C Ma 0.05 and 0.1 and grow from 0.2 (the diffusion the shift is becomes
// unstable; at h/dx 2 the spread went from 5e-4 to 2e-2). IISPH has no sound speed: its Ma is U_max
// dt / (2h), the step's largest displacement over the kernel's reach (0.2 at the velocity-CFL step
// 0.4 h / U_max, so IISPH shifts at the cap whenever the CFL sets its step). C = `coefficient`,
// default 1: with C Ma taken as U_max dt / h of our step (Courant 0.25, a quarter of that), the
// Taylor-Green vortex at Re 100 (L/dx 50, h/dx 2) lost 21 % of its kinetic energy by t = L/U; with
// C = 1, +0.6 %.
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
#include <cstdint>
#include <string>
#include <vector>

namespace sluice::models {

/// Where a fluid particle stands for the shift: inside the fluid (shifted), near the surface
/// (shifted along it), or on it (not shifted).
enum class ShiftPlace : std::uint8_t { inside, nearSurface, surface };

/// The arrays a shift works in: V_b = m_b / rho_b of every particle (formed once per shift, not
/// once per pair), each particle's shift before its scale
/// C Ma (2h)^2 and cap (zero for walls and surface particles), and where the particle stands.
template <int Dim>
struct ShiftScratch {
    std::vector<Eigen::Matrix<double, Dim, 1>> shift;
    std::vector<double> volume;
    std::vector<ShiftPlace> place;
    double inverseKernelAtDx = 1.0; ///< 1 / W(dx)
};

/// The smallest eigenvalue of the symmetric matrix M in closed form: in 2D
/// (m00 + m11) / 2 - sqrt(((m00 - m11) / 2)^2 + m01^2), in 3D Eigen's computeDirect (the roots
/// of the characteristic cubic). A tenth of the iterative solver's cost per particle in 2D. Not
/// inlined: called once per particle at the end of a pair loop, its code would otherwise crowd
/// the loop's pair terms out of the compiler's inlining budget.
template <int Dim>
[[gnu::noinline]] double smallestEigenvalue(const Eigen::Matrix<double, Dim, Dim>& M) {
    if constexpr (Dim == 2) {
        const double mean = 0.5 * (M(0, 0) + M(1, 1));
        const double half = 0.5 * (M(0, 0) - M(1, 1));
        return mean - std::sqrt(half * half + M(0, 1) * M(0, 1));
    } else {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, Dim, Dim>> solver;
        solver.computeDirect(M, Eigen::EigenvaluesOnly);
        return solver.eigenvalues().minCoeff();
    }
}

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

    /// The three sums of particle a: the shift's (without its scale), the colour gradient
    /// sum_b V_b grad_a W_ab and L_a.
    template <int Dim>
    struct Sums {
        Eigen::Matrix<double, Dim, 1> shift = Eigen::Matrix<double, Dim, 1>::Zero();
        Eigen::Matrix<double, Dim, 1> colourGradient = Eigen::Matrix<double, Dim, 1>::Zero();
        Eigen::Matrix<double, Dim, Dim> L =
            Eigen::Matrix<double, Dim, Dim>::Zero(); ///< upper triangle
    };

    /// V_b of every particle and W(dx), before the pair sums; the shifts start at zero.
    template <int Dim, class Kernel>
    void prepare(const particles::ParticleSet<Dim>& set, const Kernel& W, double dx,
                 ShiftScratch<Dim>& scratch) const {
        const auto n = static_cast<std::ptrdiff_t>(set.size());
        scratch.shift.resize(set.size());
        scratch.volume.resize(set.size());
        scratch.place.resize(set.size());
        scratch.inverseKernelAtDx = 1.0 / W.W(dx);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t b = 0; b < n; ++b) {
            scratch.volume[b] = set.mass[b] / set.density[b];
            scratch.shift[b].setZero();
            scratch.place[b] = ShiftPlace::surface;
        }
    }

    /// Neighbour b's terms in particle a's sums, from r_ab = x_a - x_b, its length r and
    /// grad_a W_ab (what a pair loop of the solver has formed already).
    template <int Dim, class Kernel>
    void addPair(Sums<Dim>& s, const Kernel& W, const Eigen::Matrix<double, Dim, 1>& rab, double r,
                 const Eigen::Matrix<double, Dim, 1>& gradW, const ShiftScratch<Dim>& scratch,
                 std::size_t b) const {
        const double ratio = W.W(r) * scratch.inverseKernelAtDx;
        const Eigen::Matrix<double, Dim, 1> VbGradW = scratch.volume[b] * gradW;
        s.shift += (1.0 + 0.2 * ratio * ratio * ratio * ratio) * VbGradW;
        s.colourGradient += VbGradW;
        // L is symmetric (grad_a W_ab is along r_ab): its upper triangle only.
        for (int i = 0; i < Dim; ++i) {
            for (int j = i; j < Dim; ++j) {
                s.L(i, j) -= VbGradW(i) * rab(j);
            }
        }
    }

    /// Fluid particle a's shift before its scale, from its sums: none on the surface, the
    /// component along the surface near it.
    template <int Dim>
    void finish(const Sums<Dim>& s, std::size_t a, ShiftScratch<Dim>& scratch) const {
        const double lambda = smallestEigenvalue<Dim>(s.L.template selfadjointView<Eigen::Upper>());
        if (lambda < settings_.surfaceThreshold) {
            scratch.shift[a].setZero();
            scratch.place[a] = ShiftPlace::surface;
            return;
        }
        auto dr = s.shift;
        scratch.place[a] = ShiftPlace::inside;
        if (lambda < settings_.nearSurfaceThreshold && s.colourGradient.norm() > 0.0) {
            // grad C points into the fluid; remove the shift's component along it.
            const auto normal = s.colourGradient.normalized().eval();
            dr -= dr.dot(normal) * normal;
            scratch.place[a] = ShiftPlace::nearSurface;
        }
        scratch.shift[a] = dr;
    }

    /// The near-surface particles' shifts lose their component towards the walls, along
    /// g_a = sum_(b wall) V_b grad_a W_ab (see above): a pass over the neighbours of those
    /// particles only, so that the pair loops carry no sum for it.
    template <int Dim, class Kernel>
    void keepOffWalls(const particles::ParticleSet<Dim>& set,
                      const particles::NeighbourSearch<Dim>& search, const Kernel& W,
                      ShiftScratch<Dim>& scratch) const {
        using Vec = Eigen::Matrix<double, Dim, 1>;
        const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t a = 0; a < n; ++a) {
            if (scratch.place[a] != ShiftPlace::nearSurface) { // only finish() marks it: fluid
                continue;
            }
            Vec g = Vec::Zero();
            for (const auto b : search.neighbours(a)) {
                if (set.kindOf(b) != particles::Kind::fluid) {
                    // grad_a W_ab formed as WCSPH's pair loop forms it (zero beyond the support,
                    // so pairs of a Verlet skin add nothing).
                    const Vec rab = search.separation(set.position[a], set.position[b]);
                    const Vec gradW = W.F(std::sqrt(rab.squaredNorm())) * rab;
                    g += scratch.volume[b] * gradW;
                }
            }
            // The particle moves by -shift (times a positive scale) and g_a points from it
            // towards the walls: shift . g_a < 0 would take it into them.
            auto& dr = scratch.shift[a];
            const double intoWalls = dr.dot(g);
            if (intoWalls < 0.0) {
                dr -= intoWalls / g.squaredNorm() * g;
            }
        }
    }

    /// Moves the fluid particles by the shifts that finish() left, scaled by
    /// -min(C Ma, largestStableMach) (2h)^2 and capped at 0.1 dx; Mach number U_max / c0
    /// (WCSPH) or U_max dt / (2h) (IISPH). First the near-surface particles' shifts lose their
    /// component towards the walls (keepOffWalls). `search` holds the lists of the positions the
    /// sums were formed at.
    template <int Dim, class Kernel>
    Result move(particles::ParticleSet<Dim>& set, const particles::NeighbourSearch<Dim>& search,
                const Kernel& W, double dx, double mach, ShiftScratch<Dim>& scratch) const {
        keepOffWalls(set, search, W, scratch);
        const double h = W.h();
        const auto n = static_cast<std::ptrdiff_t>(set.size());
        const double factor =
            -std::min(settings_.coefficient * mach, largestStableMach) * 4.0 * h * h;
        const double cap = 0.1 * dx;
        double largest = 0.0;
        long surface = 0, near = 0;
#pragma omp parallel for schedule(static) reduction(max : largest) reduction(+ : surface, near)
        for (std::ptrdiff_t a = 0; a < n; ++a) {
            if (set.kindOf(a) != particles::Kind::fluid) {
                continue;
            }
            surface += scratch.place[a] == ShiftPlace::surface;
            near += scratch.place[a] == ShiftPlace::nearSurface;
            auto dr = (factor * scratch.shift[a]).eval();
            const double length = dr.norm();
            if (length > cap) {
                dr *= cap / length;
            }
            set.position[a] += dr;
            largest = std::max(largest, std::min(length, cap));
        }
        return {largest, surface, near};
    }

    /// Moves the fluid particles of `set` by dr (Eq. above) in a pair loop of its own (a solver
    /// whose pair loop at these positions has the sums calls prepare, addPair, finish and move
    /// itself). The neighbour lists of `search` must be those of the current positions.
    template <int Dim, class Kernel>
    Result shift(particles::ParticleSet<Dim>& set, const particles::NeighbourSearch<Dim>& search,
                 const Kernel& W, double dx, double mach, ShiftScratch<Dim>& scratch) const {
        using Vec = Eigen::Matrix<double, Dim, 1>;
        prepare(set, W, dx, scratch);
        const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t a = 0; a < n; ++a) {
            if (set.kindOf(a) != particles::Kind::fluid) {
                continue;
            }
            Sums<Dim> s;
            for (const auto b : search.neighbours(a)) {
                const Vec rab = search.separation(set.position[a], set.position[b]);
                const double r = rab.norm();
                addPair(s, W, rab, r, (W.F(r) * rab).eval(), scratch, static_cast<std::size_t>(b));
            }
            finish(s, static_cast<std::size_t>(a), scratch);
        }
        return move(set, search, W, dx, mach, scratch);
    }

private:
    Settings settings_;
};

} // namespace sluice::models
