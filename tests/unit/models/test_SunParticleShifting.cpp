// SPDX-License-Identifier: Apache-2.0
// Sun et al. (2017) particle shifting (models/corrections/SunParticleShifting.hpp): it leaves a
// regular lattice where it is, makes a disordered one more regular, and does not carry
// particles out through a free surface.

#include "kernels/WendlandC2.hpp"
#include "models/corrections/SunParticleShifting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sluice;

namespace {

constexpr double dx = 0.01;

/// n x m lattice of fluid at (i + 1/2, j + 1/2) dx, optionally jittered by `jitter` dx.
particles::ParticleSet<2> lattice(int n, int m, double jitter) {
    particles::ParticleSet<2> set;
    std::mt19937 random(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::int64_t id = 0;
    for (int j = 0; j < m; ++j) {
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector2d x((i + 0.5 + jitter * u(random)) * dx,
                                    (j + 0.5 + jitter * u(random)) * dx);
            set.add(x, Eigen::Vector2d::Zero(), 1000, 0, 1000 * dx * dx, particles::Kind::fluid,
                    id++);
        }
    }
    return set;
}

/// RMS spread of the kernel sums sum_b W_ab over the particles (0 on a regular periodic lattice).
double disorder(const particles::ParticleSet<2>& set, const particles::NeighbourSearch<2>& search,
                const kernels::WendlandC2<2>& W) {
    double sum = 0, sum2 = 0;
    for (std::size_t a = 0; a < set.size(); ++a) {
        double s = W.W(0.0);
        for (const auto b : search.neighbours(a)) {
            s += W.W(search.separation(set.position[a], set.position[b]).norm());
        }
        sum += s;
        sum2 += s * s;
    }
    const double mean = sum / set.size();
    return std::sqrt(std::max(0.0, sum2 / set.size() - mean * mean)) / mean;
}

particles::PeriodicDomain<2> box(int n, int m) {
    particles::PeriodicDomain<2> d;
    d.min = Eigen::Vector2d::Zero();
    d.max = Eigen::Vector2d(n * dx, m * dx);
    d.periodic = {true, true};
    return d;
}

const models::SunParticleShifting shifting({1.0, 0.55, 0.9});
const kernels::WendlandC2<2> W(1.3 * dx);

} // namespace

TEST(SunParticleShifting, LeavesARegularLatticeWhereItIs) {
    auto set = lattice(20, 20, 0.0);
    const auto before = set.position;
    particles::NeighbourSearch<2> search(W.supportRadius(), box(20, 20));
    search.findNeighbours(set.position, set.kind);
    models::ShiftScratch<2> scratch;
    const auto r = shifting.shift(set, search, W, dx, 0.1, scratch);
    EXPECT_LT(r.largestShift, 1e-15);
    EXPECT_EQ(r.surface, 0);
    for (std::size_t i = 0; i < set.size(); ++i) {
        EXPECT_NEAR((set.position[i] - before[i]).norm(), 0.0, 1e-15);
    }
}

TEST(SunParticleShifting, MakesADisorderedLatticeMoreRegular) {
    auto set = lattice(20, 20, 0.2);
    particles::NeighbourSearch<2> search(W.supportRadius(), box(20, 20));
    search.findNeighbours(set.position, set.kind);
    const double start = disorder(set, search, W);
    models::ShiftScratch<2> scratch;
    std::vector<double> spread{start};
    for (int k = 1; k <= 100; ++k) {
        search.findNeighbours(set.position, set.kind);
        // Mach number 0.1, C = 1.
        shifting.shift(set, search, W, dx, 0.1, scratch);
        if (k % 25 == 0) {
            search.findNeighbours(set.position, set.kind);
            spread.push_back(disorder(set, search, W));
        }
    }
    std::printf("kernel-sum spread after 0, 25, 50, 75, 100 shifts: %.2e %.2e %.2e %.2e %.2e\n",
                spread[0], spread[1], spread[2], spread[3], spread[4]);
    for (std::size_t k = 1; k < spread.size(); ++k) {
        EXPECT_LT(spread[k], spread[k - 1]) << "after " << 25 * k << " shifts";
    }
    EXPECT_LT(spread.back(), 0.5 * start);
}

// C Ma = 0.8 at h/dx 2 made the kernel-sum spread grow from 5e-4 to 2e-2 in 100 shifts before
// C Ma was capped at 0.1; IISPH, whose Ma is its step's reach, depends on that cap.
TEST(SunParticleShifting, ALargeMachNumberIsCappedAtTheStableShift) {
    const kernels::WendlandC2<2> wide(2.0 * dx);
    auto set = lattice(20, 20, 0.2);
    particles::NeighbourSearch<2> search(wide.supportRadius(), box(20, 20));
    search.findNeighbours(set.position, set.kind);
    const double start = disorder(set, search, wide);
    models::ShiftScratch<2> scratch;
    double after50 = 0.0;
    for (int k = 1; k <= 100; ++k) {
        search.findNeighbours(set.position, set.kind);
        shifting.shift(set, search, wide, dx, 0.8, scratch);
        if (k == 50) {
            search.findNeighbours(set.position, set.kind);
            after50 = disorder(set, search, wide);
        }
    }
    search.findNeighbours(set.position, set.kind);
    const double end = disorder(set, search, wide);
    std::printf("h/dx 2, C Ma 0.8: kernel-sum spread %.2e -> %.2e (50 shifts) -> %.2e (100)\n",
                start, after50, end);
    EXPECT_LT(end, 0.05 * start);
    EXPECT_LT(end, 2.0 * after50); // it stays there (4.1e-4 and 4.7e-4 measured)
}

TEST(SunParticleShifting, DoesNotCarryParticlesOutThroughAFreeSurface) {
    // A jittered block, periodic along x only: its top rows are a free surface.
    auto set = lattice(20, 12, 0.1);
    auto d = box(20, 12);
    d.periodic = {true, false};
    d.min.y() = -1.0;
    d.max.y() = 1.0;
    particles::NeighbourSearch<2> search(W.supportRadius(), d);
    double top = 0;
    for (const auto& x : set.position) {
        top = std::max(top, x.y());
    }
    models::ShiftScratch<2> scratch;
    long surface = 0;
    for (int k = 0; k < 20; ++k) {
        search.findNeighbours(set.position, set.kind);
        surface = shifting.shift(set, search, W, dx, 0.1, scratch).surface;
    }
    double newTop = 0;
    for (const auto& x : set.position) {
        newTop = std::max(newTop, x.y());
    }
    std::printf("free surface: %ld surface particles, top %.5f -> %.5f m\n", surface, top, newTop);
    EXPECT_GE(surface, 20);             // about the top row and the bottom row
    EXPECT_LE(newTop, top + 0.02 * dx); // nothing pushed out through the surface
}

TEST(SunParticleShifting, DoesNotPushAFilmOnAWallIntoTheWall) {
    // A film two particles thick on a vertical wall of four layers (x < 0), periodic along y,
    // compressed (spacing 0.8 dx, its density rho0 / 0.64) and jittered: its particles by the
    // wall are near the free surface and crowded on the side away from the wall, so their shift
    // points at the wall; the surface's normal, to which the wall particles contribute, is nearly
    // the wall's and tilted by the jitter. What the projection on the surface leaves must not
    // take them towards the wall (the jet up the far wall of tutorials/wcsph/damBreakImpact2D
    // leaked through it so). Measured: the closest particle went from 0.42 to 0.45 dx off the
    // wall's surface in 20 shifts; without the walls' projection, to 0.23 dx.
    constexpr int rows = 20;      // wall rows, dx apart
    constexpr int fluidRows = 25; // fluid rows, 0.8 dx apart over the same period
    const double spacing = 0.8 * dx;
    particles::ParticleSet<2> set;
    std::mt19937 random(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::int64_t id = 0;
    for (int j = 0; j < rows; ++j) {
        for (int i = -4; i < 0; ++i) {
            set.add(Eigen::Vector2d((i + 0.5) * dx, (j + 0.5) * dx), Eigen::Vector2d::Zero(), 1000,
                    0, 1000 * dx * dx, particles::Kind::wall, id++);
        }
    }
    for (int j = 0; j < fluidRows; ++j) {
        for (int i = 0; i < 2; ++i) {
            const Eigen::Vector2d x(0.5 * dx + (i + 0.1 * u(random)) * spacing,
                                    (j + 0.5 + 0.1 * u(random)) * spacing);
            set.add(x, Eigen::Vector2d::Zero(), 1000 / 0.64, 0, 1000 * dx * dx,
                    particles::Kind::fluid, id++);
        }
    }
    auto d = box(6, rows);
    d.min.x() = -4 * dx;
    d.periodic = {false, true};
    particles::NeighbourSearch<2> search(W.supportRadius(), d);
    const auto closest = [&] {
        double x = 1.0;
        for (std::size_t a = 0; a < set.size(); ++a) {
            if (set.kindOf(a) == particles::Kind::fluid) {
                x = std::min(x, set.position[a].x());
            }
        }
        return x;
    };
    const double before = closest();
    models::ShiftScratch<2> scratch;
    long nearSurface = 0;
    for (int k = 0; k < 20; ++k) {
        search.findNeighbours(set.position, set.kind);
        nearSurface = shifting.shift(set, search, W, dx, 0.1, scratch).nearSurface;
    }
    const double after = closest();
    std::printf("film on a wall: %ld near-surface particles, closest to the wall %.4f -> %.4f dx\n",
                nearSurface, before / dx, after / dx);
    EXPECT_GE(nearSurface, fluidRows / 2); // the particles by the wall are near the surface
    EXPECT_GE(after, before - 0.01 * dx);
}
