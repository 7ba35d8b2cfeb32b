// SPDX-License-Identifier: Apache-2.0
// The cell-list search must find exactly the pairs a brute-force search finds: random clouds in
// 2D and 3D, with and without periodic directions, and lattices whose particles sit exactly on
// cell faces.

#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

using namespace sluice::particles;

namespace {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

/// Brute force: every pair, every periodic image, no shared code with the cell list.
template <int Dim>
double bruteDistance(const Vec<Dim>& a, const Vec<Dim>& b,
                     const std::optional<PeriodicDomain<Dim>>& d) {
    double best = 1e300;
    const int images = 3; // two particles a period outside on either side: 3 periods apart
    std::array<int, Dim> shift{};
    const auto visit = [&](auto&& self, int axis) -> void {
        if (axis == Dim) {
            Vec<Dim> s = b;
            for (int k = 0; k < Dim; ++k) {
                if (shift[k] != 0) {
                    s[k] += shift[k] * (d->max[k] - d->min[k]);
                }
            }
            best = std::min(best, (a - s).norm());
            return;
        }
        const bool wraps = d && d->periodic[axis];
        for (int m = wraps ? -images : 0; m <= (wraps ? images : 0); ++m) {
            shift[axis] = m;
            self(self, axis + 1);
        }
    };
    visit(visit, 0);
    return best;
}

template <int Dim>
void compareWithBruteForce(const std::vector<Vec<Dim>>& x, double radius,
                           const std::optional<PeriodicDomain<Dim>>& domain) {
    NeighbourSearch<Dim> search(radius, domain);
    search.findNeighbours(x);
    const double band = 1e-12 * radius; // pairs this close to the radius may go either way
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const auto list = search.neighbours(i);
        const std::set<std::uint32_t> found(list.begin(), list.end());
        ASSERT_EQ(found.size(), list.size()) << "duplicate neighbour of " << i;
        EXPECT_EQ(found.count(static_cast<std::uint32_t>(i)), 0u)
            << "a particle is its own neighbour";
        for (const auto j : found) {
            EXPECT_LT(bruteDistance<Dim>(x[i], x[j], domain), radius + band) << i << " " << j;
            const auto back = search.neighbours(j);
            EXPECT_NE(std::find(back.begin(), back.end(), i), back.end()) << "asymmetric pair";
        }
        for (std::size_t j = 0; j < x.size(); ++j) {
            if (j != i && bruteDistance<Dim>(x[i], x[j], domain) < radius - band) {
                EXPECT_EQ(found.count(static_cast<std::uint32_t>(j)), 1u)
                    << "missed pair " << i << " " << j;
                ++pairs;
            }
        }
    }
    EXPECT_GT(pairs, x.size()); // the test means something: many pairs exist
}

template <int Dim>
std::vector<Vec<Dim>> randomCloud(std::size_t n, double size, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, size);
    std::vector<Vec<Dim>> x(n);
    for (auto& p : x) {
        for (int k = 0; k < Dim; ++k) {
            p[k] = u(rng);
        }
    }
    return x;
}

/// Points on multiples of `step`, which are the cell faces when step divides the cell size.
template <int Dim>
std::vector<Vec<Dim>> faceLattice(int n, double step) {
    std::vector<Vec<Dim>> x;
    const int nz = Dim == 3 ? n : 1;
    for (int k = 0; k < nz; ++k) {
        for (int j = 0; j < n; ++j) {
            for (int i = 0; i < n; ++i) {
                Vec<Dim> p;
                p[0] = i * step;
                p[1] = j * step;
                if constexpr (Dim == 3) {
                    p[2] = k * step;
                }
                x.push_back(p);
            }
        }
    }
    return x;
}

template <int Dim>
PeriodicDomain<Dim> unitDomain(std::array<bool, Dim> periodic) {
    return {Vec<Dim>::Zero(), Vec<Dim>::Ones(), periodic};
}

} // namespace

TEST(NeighbourSearch, RandomCloud2D) {
    compareWithBruteForce<2>(randomCloud<2>(1500, 1.0, 1), 0.06, std::nullopt);
}

TEST(NeighbourSearch, RandomCloud3D) {
    compareWithBruteForce<3>(randomCloud<3>(1500, 1.0, 2), 0.15, std::nullopt);
}

TEST(NeighbourSearch, RandomCloud2DPeriodicX) {
    compareWithBruteForce<2>(randomCloud<2>(1500, 1.0, 3), 0.07, unitDomain<2>({true, false}));
}

TEST(NeighbourSearch, RandomCloud2DPeriodicBoth) {
    compareWithBruteForce<2>(randomCloud<2>(1500, 1.0, 4), 0.07, unitDomain<2>({true, true}));
}

TEST(NeighbourSearch, RandomCloud3DPeriodicXZ) {
    compareWithBruteForce<3>(randomCloud<3>(1500, 1.0, 5), 0.16,
                             unitDomain<3>({true, false, true}));
}

TEST(NeighbourSearch, ParticlesExactlyOnCellFaces) {
    // radius 0.1 in a unit periodic box: cells of exactly 0.1, particles on every face.
    compareWithBruteForce<2>(faceLattice<2>(20, 0.05), 0.1, std::nullopt);
    compareWithBruteForce<2>(faceLattice<2>(20, 0.05), 0.1, unitDomain<2>({true, true}));
    compareWithBruteForce<3>(faceLattice<3>(10, 0.1), 0.2, std::nullopt);
    compareWithBruteForce<3>(faceLattice<3>(10, 0.1), 0.3, unitDomain<3>({true, true, true}));
}

TEST(NeighbourSearch, ParticlesOutsideThePeriodicBoxAreWrapped) {
    auto x = randomCloud<2>(800, 1.0, 6);
    for (std::size_t i = 0; i < x.size(); i += 3) {
        x[i][0] += (i % 2 ? 1.0 : -1.0); // one period out
    }
    compareWithBruteForce<2>(x, 0.08, unitDomain<2>({true, false}));
}

TEST(NeighbourSearch, RefusesAPeriodShorterThanThreeRadii) {
    EXPECT_THROW(NeighbourSearch<2>(0.4, unitDomain<2>({true, false})), std::invalid_argument);
    EXPECT_NO_THROW(NeighbourSearch<2>(0.3, unitDomain<2>({true, false})));
}

TEST(NeighbourSearch, CellOrderIsAPermutationSortedByCell) {
    auto x = randomCloud<3>(3000, 1.0, 7);
    NeighbourSearch<3> search(0.1);
    search.build(x);
    auto order = search.cellOrder();
    std::vector<std::size_t> sorted(order.begin(), order.end());
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        ASSERT_EQ(sorted[i], i);
    }
    // Reordering the particles keeps the pairs (as sets of ids).
    ParticleSet<3> set;
    for (std::size_t i = 0; i < x.size(); ++i) {
        set.add(x[i], Eigen::Vector3d::Zero(), 1000.0, 0.0, 1.0, Kind::fluid,
                static_cast<std::int64_t>(i));
    }
    search.findNeighbours(set.position);
    std::set<std::pair<std::int64_t, std::int64_t>> before;
    for (std::size_t i = 0; i < set.size(); ++i) {
        for (auto j : search.neighbours(i)) {
            before.insert({set.id[i], set.id[j]});
        }
    }
    set.reorder(order);
    ASSERT_TRUE(set.consistent());
    search.findNeighbours(set.position);
    std::set<std::pair<std::int64_t, std::int64_t>> after;
    for (std::size_t i = 0; i < set.size(); ++i) {
        for (auto j : search.neighbours(i)) {
            after.insert({set.id[i], set.id[j]});
        }
    }
    EXPECT_EQ(before, after);
    // In cell order, the particles of one cell are contiguous: a second build is the identity.
    search.build(set.position);
    for (std::size_t i = 0; i < set.size(); ++i) {
        ASSERT_EQ(search.cellOrder()[i], i);
    }
}

TEST(NeighbourSearch, PointQueriesMatchBruteForce) {
    const auto x = randomCloud<2>(2000, 1.0, 8);
    NeighbourSearch<2> search(0.05, unitDomain<2>({true, false}));
    search.build(x);
    for (const Vec<2>& p :
         {Vec<2>(0.5, 0.5), Vec<2>(0.001, 0.3), Vec<2>(0.999, 0.0), Vec<2>(2.3, 0.7)}) {
        std::set<std::size_t> found;
        search.forEachNeighbourOf(p, x, [&](std::size_t j) { found.insert(j); });
        std::set<std::size_t> expected;
        const std::optional<PeriodicDomain<2>> d = unitDomain<2>({true, false});
        Vec<2> wrapped = p;
        wrapped[0] -= std::floor(wrapped[0]);
        for (std::size_t j = 0; j < x.size(); ++j) {
            if (bruteDistance<2>(wrapped, x[j], d) < 0.05) {
                expected.insert(j);
            }
        }
        EXPECT_EQ(found, expected);
    }
}

TEST(NeighbourSearch, WallsListOnlyTheirFluidNeighbours) {
    // Half the particles are walls (kind 1): a wall lists exactly its fluid neighbours, a fluid
    // particle every neighbour.
    const auto x = randomCloud<3>(2000, 1.0, 9);
    std::vector<std::int32_t> kind(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        kind[i] = x[i].x() < 0.5 ? 0 : 1; // fluid on the left, walls on the right
    }
    NeighbourSearch<3> search(0.12);
    search.findNeighbours(x, kind);
    std::size_t wallsWithFluid = 0, wallsAlone = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        std::set<std::uint32_t> expected;
        for (std::size_t j = 0; j < x.size(); ++j) {
            if (j != i && (x[i] - x[j]).norm() < 0.12 && (kind[i] == 0 || kind[j] == 0)) {
                expected.insert(static_cast<std::uint32_t>(j));
            }
        }
        const auto list = search.neighbours(i);
        EXPECT_EQ(std::set<std::uint32_t>(list.begin(), list.end()), expected) << "particle " << i;
        if (kind[i] == 1) {
            (expected.empty() ? wallsAlone : wallsWithFluid) += 1;
        }
    }
    EXPECT_GT(wallsWithFluid, 50u);
    EXPECT_GT(wallsAlone, 50u);
}

TEST(NeighbourSearch, AdoptingTheCellOrderGivesTheListsOfARebuild) {
    auto x = randomCloud<2>(3000, 1.0, 10);
    std::vector<std::int32_t> kind(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        kind[i] = i % 5 == 0 ? 1 : 0;
    }
    NeighbourSearch<2> adopted(0.05, unitDomain<2>({true, false}));
    adopted.build(x);
    const auto order = adopted.cellOrder();
    std::vector<Vec<2>> sorted(x.size());
    std::vector<std::int32_t> sortedKind(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        sorted[i] = x[order[i]];
        sortedKind[i] = kind[order[i]];
    }
    adopted.adoptCellOrder();
    adopted.listNeighbours(sorted, sortedKind);
    NeighbourSearch<2> rebuilt(0.05, unitDomain<2>({true, false}));
    rebuilt.findNeighbours(sorted, sortedKind);
    ASSERT_EQ(adopted.entryCount(), rebuilt.entryCount());
    EXPECT_GT(adopted.entryCount(), x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        const auto a = adopted.neighbours(i);
        const auto b = rebuilt.neighbours(i);
        ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "particle " << i;
        EXPECT_EQ(adopted.cellOrder()[i], i);
    }
}

// A position that is not finite (a particle that blew up within a step) has no cell: the search
// refuses it with an error naming the particle, where its counting sort used to write out of
// bounds (heap corruption, found in a shifted dam break: malloc() aborted the solver).
TEST(NeighbourSearch, RefusesAPositionThatIsNotFinite) {
    std::vector<Vec<2>> positions{{0.0, 0.0}, {0.01, 0.0}, {0.0, 0.01}};
    positions.push_back(Vec<2>(std::nan(""), 0.0));
    NeighbourSearch<2> search(0.03);
    try {
        search.findNeighbours(positions);
        FAIL() << "a NaN position was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("particle 3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
    }
    positions.back() = Vec<2>(0.01, std::numeric_limits<double>::infinity());
    EXPECT_THROW(search.findNeighbours(positions), std::runtime_error);
    positions.pop_back(); // and the search still works on good positions
    search.findNeighbours(positions);
    EXPECT_EQ(search.neighbours(0).size(), 2u);
}

// Verlet skin: the lists hold the pairs within radius + skin (brute force), listsHold() stays true
// while every particle has moved at most half the skin (and then the lists still hold every pair
// within the radius of the moved particles), and turns false past it or after forgetLists().
TEST(NeighbourSearch, TheSkinListsMoreAndHoldsUntilAParticleMovedHalfOfIt) {
    constexpr int D = 3;
    const double radius = 0.1, skin = 0.02;
    auto x = randomCloud<D>(1500, 1.0, 7);
    const std::optional<PeriodicDomain<D>> domain = unitDomain<D>({true, false, true});
    NeighbourSearch<D> search(radius, domain, skin);
    EXPECT_DOUBLE_EQ(search.radius(), radius + skin);
    EXPECT_FALSE(search.listsHold(x)); // nothing listed yet
    search.findNeighbours(x);
    EXPECT_TRUE(search.listsHold(x));
    std::size_t inSkin = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const auto list = search.neighbours(i);
        const std::set<std::uint32_t> found(list.begin(), list.end());
        for (std::size_t j = 0; j < x.size(); ++j) {
            const double d = bruteDistance<D>(x[i], x[j], domain);
            if (j != i && d < radius + skin - 1e-12) {
                EXPECT_EQ(found.count(static_cast<std::uint32_t>(j)), 1u) << i << " " << j;
                inSkin += d >= radius ? 1 : 0;
            }
        }
    }
    EXPECT_GT(inSkin, x.size()); // the skin holds pairs beyond the radius
    // Every particle moves by just under half the skin: the lists hold, and they hold every
    // pair within the radius of the moved particles.
    std::mt19937 rng(3);
    std::normal_distribution<double> g(0.0, 1.0);
    auto moved = x;
    for (auto& p : moved) {
        Vec<D> dir(g(rng), g(rng), g(rng));
        p += 0.499 * skin * dir.normalized();
    }
    EXPECT_TRUE(search.listsHold(moved));
    for (std::size_t i = 0; i < x.size(); ++i) {
        const auto list = search.neighbours(i);
        const std::set<std::uint32_t> found(list.begin(), list.end());
        for (std::size_t j = 0; j < x.size(); ++j) {
            if (j != i && bruteDistance<D>(moved[i], moved[j], domain) < radius) {
                EXPECT_EQ(found.count(static_cast<std::uint32_t>(j)), 1u) << i << " " << j;
            }
        }
    }
    // One particle past half the skin: they do not hold.
    moved[42] = x[42] + Vec<D>(0.501 * skin, 0.0, 0.0);
    EXPECT_FALSE(search.listsHold(moved));
    // A wrap across the periodic x direction is no displacement.
    auto wrapped = x;
    wrapped[5][0] += 1.0;
    EXPECT_TRUE(search.listsHold(wrapped));
    search.forgetLists();
    EXPECT_FALSE(search.listsHold(x));
    // Without a skin the lists never hold: the solvers list every step.
    NeighbourSearch<D> plain(radius, domain);
    plain.findNeighbours(x);
    EXPECT_FALSE(plain.listsHold(x));
    EXPECT_THROW(NeighbourSearch<D>(radius, domain, -0.01), std::invalid_argument);
}

TEST(NeighbourSearch, RoundToNearestIsNearbyint) {
    // Every half-integer (the ties, to even), values on either side of them, and random ones
    // over the range a separation over a period takes and far beyond it.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> wide(-1e12, 1e12);
    std::vector<double> xs;
    for (int k = -40; k <= 40; ++k) {
        const double half = 0.5 * k;
        xs.insert(xs.end(), {half, std::nextafter(half, -1e300), std::nextafter(half, 1e300)});
    }
    for (int k = 0; k < 100000; ++k) {
        xs.push_back(k % 2 ? wide(rng) : wide(rng) * 1e-12);
    }
    xs.insert(xs.end(), {0.0, -0.0, 0x1p50 + 0.5, -0x1p50 - 0.5, 0x1p51 - 1.0});
    for (const double x : xs) {
        ASSERT_EQ(roundToNearest(x), std::nearbyint(x)) << x;
    }
}

// The first listing sizes each thread's buffer to its pairs; a later listing with four times as
// many pairs must grow the buffers (by a quarter at a time) and still list every pair, as a
// search that lists the dense cloud first does.
TEST(NeighbourSearch, ListsOutgrowingTheFirstListingsBuffersStayRight) {
    const auto sparse = randomCloud<2>(4000, 1.0, 11);
    std::vector<Vec<2>> dense = sparse;
    for (auto& p : dense) {
        p *= 0.5; // the same particles in a quarter of the area
    }
    NeighbourSearch<2> search(0.04);
    search.findNeighbours(sparse);
    const std::size_t sparseEntries = search.entryCount();
    search.findNeighbours(dense);
    NeighbourSearch<2> fresh(0.04);
    fresh.findNeighbours(dense);
    EXPECT_GT(search.entryCount(), 3 * sparseEntries);
    ASSERT_EQ(search.entryCount(), fresh.entryCount());
    for (std::size_t i = 0; i < dense.size(); ++i) {
        const auto a = search.neighbours(i);
        const auto b = fresh.neighbours(i);
        ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "particle " << i;
    }
    compareWithBruteForce<2>(dense, 0.04, std::nullopt);
}

// One GatherBuffer permutes arrays of every type in turn: each field's new element i is its old
// element order[i], the inverse permutation brings every field back, and keep() drops the others.
TEST(ParticleSet, ReorderAndKeepThroughOneGatherBuffer) {
    ParticleSet<3> set;
    std::vector<Eigen::Vector3d> extra;
    const std::size_t n = 1000;
    for (std::size_t i = 0; i < n; ++i) {
        const double s = static_cast<double>(i);
        set.add(Eigen::Vector3d(s, 2 * s, 3 * s), Eigen::Vector3d(-s, 0, s), 1000 + s, s, 1 + s,
                i % 3 ? Kind::fluid : Kind::wall, static_cast<std::int64_t>(10 * i));
        extra.emplace_back(s, s, -s);
    }
    const ParticleSet<3> original = set;
    std::vector<std::size_t> order(n);
    std::mt19937 rng(12);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    GatherBuffer buffer;
    set.reorder(order, buffer);
    buffer.apply(extra, order);
    ASSERT_TRUE(set.consistent());
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t o = order[i];
        ASSERT_EQ(set.position[i], original.position[o]);
        ASSERT_EQ(set.velocity[i], original.velocity[o]);
        ASSERT_EQ(set.density[i], original.density[o]);
        ASSERT_EQ(set.pressure[i], original.pressure[o]);
        ASSERT_EQ(set.mass[i], original.mass[o]);
        ASSERT_EQ(set.kind[i], original.kind[o]);
        ASSERT_EQ(set.id[i], original.id[o]);
        ASSERT_EQ(extra[i], Eigen::Vector3d(o, o, -1.0 * o));
    }
    EXPECT_EQ(buffer.capacityBytes(), n * sizeof(double)); // one number per particle
    std::vector<std::size_t> inverse(n);
    for (std::size_t i = 0; i < n; ++i) {
        inverse[order[i]] = i;
    }
    set.reorder(inverse, buffer);
    EXPECT_EQ(set.position, original.position);
    EXPECT_EQ(set.id, original.id);
    EXPECT_EQ(set.kind, original.kind);
    const std::vector<std::size_t> kept{999, 3, 500};
    set.keep(kept, buffer);
    ASSERT_EQ(set.size(), 3u);
    ASSERT_TRUE(set.consistent());
    EXPECT_EQ(set.id, (std::vector<std::int64_t>{9990, 30, 5000}));
    EXPECT_EQ(set.density[1], 1003.0);
}

// Listed with kinds, fixed walls (kind 1) are not watched: they do not move. Fluid particles and
// moving walls are, in single precision, far from the origin too (a cloud 1 km away, 1 m across:
// a float of the coordinates themselves would be 6e-5 m off, of their offsets from the grid's
// centre 4e-8 m), so that a move just under half the skin holds there and one just over does not.
TEST(NeighbourSearch, TheSkinWatchesEveryParticleButFixedWalls) {
    constexpr int D = 3;
    const double radius = 0.1, skin = 0.02;
    auto x = randomCloud<D>(1500, 1.0, 13);
    for (auto& p : x) {
        p += Vec<D>(1000.0, -1000.0, 500.0);
    }
    std::vector<std::int32_t> kind(x.size(), 0);
    for (std::size_t i = 0; i < x.size(); i += 3) {
        kind[i] = i % 2 ? 1 : 2; // fixed and moving walls among the fluid
    }
    NeighbourSearch<D> search(radius, std::nullopt, skin);
    search.findNeighbours(x, kind);
    ASSERT_TRUE(search.listsHold(x));
    for (const std::size_t i : {std::size_t{3}, std::size_t{6}, std::size_t{7}}) {
        // 3: fixed wall, 6: moving wall, 7: fluid
        auto moved = x;
        moved[i] += Vec<D>(0.0, 0.49 * skin, 0.0);
        EXPECT_TRUE(search.listsHold(moved)) << i;
        moved[i] = x[i] + Vec<D>(0.0, 0.51 * skin, 0.0);
        EXPECT_EQ(search.listsHold(moved), kind[i] == 1) << i;
    }
    // Without kinds every particle is watched.
    search.findNeighbours(x);
    auto moved = x;
    moved[3] += Vec<D>(0.51 * skin, 0.0, 0.0);
    EXPECT_FALSE(search.listsHold(moved));
}
