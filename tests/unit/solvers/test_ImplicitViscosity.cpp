// SPDX-License-Identifier: Apache-2.0
// The implicit viscous step (seed Eq. 3-22, solvers/common/ImplicitViscosity.hpp):
// - a shear wave v_x = U sin(k y) on a periodic lattice decays in one step of size dt by
//   1 / (1 + nu k^2 dt), the backward-Euler factor of nu lap v, within 2 %, for Morris and
//   Cleary, 2D and 3D, from nu k^2 dt = 0.1 (nearly explicit) to 10 (far past the explicit
//   limit);
// - for a small step it agrees with the explicit pair terms the solvers use (model.pair);
// - for a large step (nu dt / dx^2 = 5) its solution satisfies Eq. 3-22 as the explicit pair
//   terms write it, v - dt a^v(v) = v*, with fixed walls and with Adami's mirrored walls (whose
//   no-slip velocity is that of the solution);
// - with walls at rest it never adds kinetic energy, and it stops at its tolerance.

#include "kernels/WendlandC2.hpp"
#include "models/viscosity/ClearyViscosity.hpp"
#include "models/viscosity/MorrisViscosity.hpp"
#include "solvers/common/ImplicitViscosity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace sluice;

namespace {

constexpr double rho0 = 1000.0, nu = 1.0e-3;
using Walls = solvers::ImplicitViscosity<2>::WallVelocity;

template <int Dim>
struct Lattice {
    particles::ParticleSet<Dim> set;
    std::optional<particles::PeriodicDomain<Dim>> domain;
    double dx = 0;
};

/// n^d fluid particles on a unit periodic square or cube; `wallRows` rows at y < 0 and
/// y >= 1 become walls (and y is then not periodic).
template <int Dim>
Lattice<Dim> lattice(int n, int wallRows = 0) {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    Lattice<Dim> l;
    l.dx = 1.0 / n;
    particles::PeriodicDomain<Dim> d;
    d.min = Vec::Zero();
    d.max = Vec::Ones();
    d.periodic.fill(true);
    if (wallRows > 0) {
        d.periodic[1] = false;
        d.min[1] = -1.0;
        d.max[1] = 2.0;
    }
    l.domain = d;
    const double mass = rho0 * std::pow(l.dx, Dim);
    const int nz = Dim == 3 ? n : 1;
    std::int64_t id = 0;
    for (int k = 0; k < nz; ++k) {
        for (int j = -wallRows; j < n + wallRows; ++j) {
            for (int i = 0; i < n; ++i) {
                Vec x;
                x[0] = (i + 0.5) * l.dx;
                x[1] = (j + 0.5) * l.dx;
                if constexpr (Dim == 3) {
                    x[2] = (k + 0.5) * l.dx;
                }
                const bool wall = j < 0 || j >= n;
                l.set.add(x, Vec::Zero(), rho0, 0.0, mass,
                          wall ? particles::Kind::wall : particles::Kind::fluid, id++);
            }
        }
    }
    return l;
}

/// The amplitude of sin(k y) in v_x over the fluid.
template <int Dim>
double shearAmplitude(const particles::ParticleSet<Dim>& set, double k) {
    double num = 0, den = 0;
    for (std::size_t i = 0; i < set.size(); ++i) {
        const double s = std::sin(k * set.position[i].y());
        num += set.velocity[i].x() * s;
        den += s * s;
    }
    return num / den;
}

template <int Dim, class Viscosity>
void checkShearWave(double hOverDx, double xi, int n) {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    const double k = 2.0 * std::numbers::pi;
    for (const double nuk2dt : {0.1, 1.0, 10.0}) {
        auto l = lattice<Dim>(n);
        for (std::size_t i = 0; i < l.set.size(); ++i) {
            l.set.velocity[i] = Vec::Zero();
            l.set.velocity[i].x() = std::sin(k * l.set.position[i].y());
        }
        const kernels::WendlandC2<Dim> W(hOverDx * l.dx);
        particles::NeighbourSearch<Dim> search(W.supportRadius(), l.domain);
        search.findNeighbours(l.set.position, l.set.kind);
        const Viscosity model(nu * rho0, 0.01 * l.dx * l.dx, xi);
        solvers::ImplicitViscosity<Dim> solver({1.0e-8, 500});
        const double dt = nuk2dt / (nu * k * k);
        const auto r =
            solver.solve(l.set, search, W, model,
                         solvers::ImplicitViscosity<Dim>::WallVelocity::fixed, l.set.velocity, dt);
        const double factor = shearAmplitude(l.set, k);
        const double expected = 1.0 / (1.0 + nuk2dt);
        std::printf("%dD %s h/dx %.1f: nu k^2 dt = %4.1f: decay %.5f, 1/(1 + nu k^2 dt) = %.5f "
                    "(%+.2f %%), %d iterations, residual %.1e\n",
                    Dim, Viscosity::name, hOverDx, nuk2dt, factor, expected,
                    100 * (factor / expected - 1), r.iterations, r.residual);
        EXPECT_TRUE(r.converged);
        EXPECT_LT(r.residual, 1.0e-8);
        EXPECT_NEAR(factor / expected, 1.0, 0.02) << Viscosity::name << " nu k^2 dt " << nuk2dt;
        // Nothing but the shear mode: v_y stays zero, v_x keeps its shape.
        double off = 0;
        for (std::size_t i = 0; i < l.set.size(); ++i) {
            off = std::max(off, std::abs(l.set.velocity[i].x() -
                                         factor * std::sin(k * l.set.position[i].y())));
            off = std::max(off, std::abs(l.set.velocity[i].y()));
        }
        EXPECT_LT(off, 1e-6 * factor);
    }
}

TEST(ImplicitViscosity, ShearWaveDecaysByTheBackwardEulerFactorMorris2D) {
    checkShearWave<2, models::MorrisViscosity>(2.0, 4.963, 40);
}

TEST(ImplicitViscosity, ShearWaveDecaysByTheBackwardEulerFactorCleary2D) {
    checkShearWave<2, models::ClearyViscosity>(1.3, 4.963, 40);
}

TEST(ImplicitViscosity, ShearWaveDecaysByTheBackwardEulerFactorMorris3D) {
    checkShearWave<3, models::MorrisViscosity>(2.0, 5.8, 32);
}

TEST(ImplicitViscosity, ShearWaveDecaysByTheBackwardEulerFactorCleary3D) {
    checkShearWave<3, models::ClearyViscosity>(1.3, 5.8, 16);
}

/// A perturbed lattice between walls, with random velocities and densities.
Lattice<2> randomChannel() {
    using Vec = Eigen::Vector2d;
    auto l = lattice<2>(24, 3);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < l.set.size(); ++i) {
        l.set.position[i] += 0.1 * l.dx * Vec(u(random), u(random));
        l.set.density[i] = rho0 * (1.0 + 0.01 * u(random));
        l.set.velocity[i] = Vec(u(random), u(random));
    }
    return l;
}

/// dt a^v of every fluid particle from the explicit pair terms, the walls entering with
/// wallVelocity, or (when empty) with Adami's mirror 2 u_w - sum W_wf v_f / sum W_wf.
template <class Viscosity>
std::vector<Eigen::Vector2d>
explicitAcceleration(const Lattice<2>& l, const particles::NeighbourSearch<2>& search,
                     const kernels::WendlandC2<2>& W, const Viscosity& model,
                     std::vector<Eigen::Vector2d> wallVelocity) {
    using Vec = Eigen::Vector2d;
    const auto& set = l.set;
    if (wallVelocity.empty()) {
        wallVelocity.assign(set.size(), Vec::Zero());
        for (std::size_t w = 0; w < set.size(); ++w) {
            double sum = 0;
            Vec sumV = Vec::Zero();
            for (const auto f : search.neighbours(w)) {
                if (set.kindOf(w) != particles::Kind::fluid &&
                    set.kindOf(f) == particles::Kind::fluid) {
                    const double Wwf =
                        W.W(search.separation(set.position[w], set.position[f]).norm());
                    sum += Wwf;
                    sumV += Wwf * set.velocity[f];
                }
            }
            wallVelocity[w] = sum > 0 ? Vec(2.0 * set.velocity[w] - sumV / sum) : set.velocity[w];
        }
    }
    std::vector<Vec> a(set.size(), Vec::Zero());
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (set.kindOf(i) != particles::Kind::fluid) {
            continue;
        }
        for (const auto b : search.neighbours(i)) {
            const Vec rab = search.separation(set.position[i], set.position[b]);
            const double r = rab.norm();
            const Vec vb =
                set.kindOf(b) == particles::Kind::fluid ? set.velocity[b] : wallVelocity[b];
            a[i] += model.pair(set.mass[b], set.density[i], set.density[b], rab, r * r,
                               Vec(set.velocity[i] - vb), Vec(W.F(r) * rab));
        }
    }
    return a;
}

template <class Viscosity>
void checkAgainstExplicitTerms() {
    using Vec = Eigen::Vector2d;
    auto l = randomChannel();
    const std::vector<Vec> wallVelocity = l.set.velocity; // walls: some no-slip velocity
    const kernels::WendlandC2<2> W(1.3 * l.dx);
    particles::NeighbourSearch<2> search(W.supportRadius(), l.domain);
    search.findNeighbours(l.set.position, l.set.kind);
    const Viscosity model(nu * rho0, 0.01 * l.dx * l.dx, 4.963);
    const auto explicitA = explicitAcceleration(l, search, W, model, wallVelocity);
    const auto start = l.set.velocity;
    const double dt = 1.0e-4 * l.dx * l.dx / nu; // nu dt / dx^2 = 1e-4
    solvers::ImplicitViscosity<2> solver({1.0e-12, 200});
    const auto r = solver.solve(l.set, search, W, model, Walls::fixed, wallVelocity, dt);
    EXPECT_TRUE(r.converged);
    double worst = 0, scale = 0;
    for (std::size_t a = 0; a < l.set.size(); ++a) {
        if (l.set.kindOf(a) == particles::Kind::fluid) {
            const Vec implicitAcceleration = (l.set.velocity[a] - start[a]) / dt;
            worst = std::max(worst, (implicitAcceleration - explicitA[a]).norm());
            scale = std::max(scale, explicitA[a].norm());
        } else {
            EXPECT_EQ(l.set.velocity[a], start[a]) << "a wall's velocity changed";
        }
    }
    // Backward Euler differs from the explicit term by O(dt L): 1e-4 times a few.
    EXPECT_LT(worst, 2.0e-3 * scale) << Viscosity::name;
}

template <class Viscosity>
void checkSolutionSatisfiesTheImplicitEquation(Walls walls) {
    using Vec = Eigen::Vector2d;
    auto l = randomChannel();
    const std::vector<Vec> fixedWallVelocity = l.set.velocity;
    const kernels::WendlandC2<2> W(1.3 * l.dx);
    particles::NeighbourSearch<2> search(W.supportRadius(), l.domain);
    search.findNeighbours(l.set.position, l.set.kind);
    const Viscosity model(nu * rho0, 0.01 * l.dx * l.dx, 4.963);
    const auto vStar = l.set.velocity;
    const double dt = 5.0 * l.dx * l.dx / nu;
    solvers::ImplicitViscosity<2> solver({1.0e-10, 1000});
    const auto r = solver.solve(l.set, search, W, model, walls, fixedWallVelocity, dt);
    const auto a = explicitAcceleration(
        l, search, W, model, walls == Walls::fixed ? fixedWallVelocity : std::vector<Vec>{});
    double worst = 0, scale = 0;
    for (std::size_t i = 0; i < l.set.size(); ++i) {
        if (l.set.kindOf(i) == particles::Kind::fluid) {
            worst = std::max(worst, (l.set.velocity[i] - dt * a[i] - vStar[i]).norm());
            scale = std::max(scale, vStar[i].norm());
        }
    }
    std::printf("%s, %s walls, nu dt / dx^2 = 5: %d iterations, residual %.1e, "
                "max |v - dt a(v) - v*| / max |v*| = %.1e\n",
                Viscosity::name, walls == Walls::fixed ? "fixed" : "mirrored", r.iterations,
                r.residual, worst / scale);
    EXPECT_TRUE(r.converged);
    EXPECT_LT(worst, 1.0e-8 * scale);
}

} // namespace

TEST(ImplicitViscosity, SmallStepAgreesWithTheExplicitTermsMorris) {
    checkAgainstExplicitTerms<models::MorrisViscosity>();
}

TEST(ImplicitViscosity, SmallStepAgreesWithTheExplicitTermsCleary) {
    checkAgainstExplicitTerms<models::ClearyViscosity>();
}

TEST(ImplicitViscosity, SolutionSatisfiesTheImplicitEquationWithFixedWalls) {
    checkSolutionSatisfiesTheImplicitEquation<models::MorrisViscosity>(Walls::fixed);
    checkSolutionSatisfiesTheImplicitEquation<models::ClearyViscosity>(Walls::fixed);
}

TEST(ImplicitViscosity, SolutionSatisfiesTheImplicitEquationWithMirroredWalls) {
    checkSolutionSatisfiesTheImplicitEquation<models::MorrisViscosity>(Walls::mirrored);
    checkSolutionSatisfiesTheImplicitEquation<models::ClearyViscosity>(Walls::mirrored);
}

TEST(ImplicitViscosity, NeverAddsKineticEnergyAndStopsAtItsTolerance) {
    using Vec = Eigen::Vector2d;
    std::mt19937 random(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const double tolerance : {1.0e-3, 1.0e-6}) {
        auto l = lattice<2>(24, 3);
        double before = 0;
        for (std::size_t i = 0; i < l.set.size(); ++i) {
            if (l.set.kindOf(i) == particles::Kind::fluid) {
                l.set.velocity[i] = Vec(u(random), u(random));
                before += 0.5 * l.set.mass[i] * l.set.velocity[i].squaredNorm();
            }
        }
        const std::vector<Vec> wallsAtRest(l.set.size(), Vec::Zero());
        const kernels::WendlandC2<2> W(1.3 * l.dx);
        particles::NeighbourSearch<2> search(W.supportRadius(), l.domain);
        search.findNeighbours(l.set.position, l.set.kind);
        const models::ClearyViscosity model(nu * rho0, 0.01 * l.dx * l.dx, 4.963);
        solvers::ImplicitViscosity<2> solver({tolerance, 500});
        const auto r = solver.solve(l.set, search, W, model, Walls::fixed, wallsAtRest,
                                    5.0 * l.dx * l.dx / nu);
        double after = 0;
        for (std::size_t i = 0; i < l.set.size(); ++i) {
            if (l.set.kindOf(i) == particles::Kind::fluid) {
                after += 0.5 * l.set.mass[i] * l.set.velocity[i].squaredNorm();
            }
        }
        std::printf("tolerance %.0e: %d iterations, residual %.2e, kinetic energy %.4g -> %.4g\n",
                    tolerance, r.iterations, r.residual, before, after);
        EXPECT_TRUE(r.converged);
        EXPECT_LE(r.residual, tolerance);
        EXPECT_GT(r.iterations, 1);
        EXPECT_LT(after, before);
    }
}
