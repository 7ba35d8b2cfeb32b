// SPDX-License-Identifier: Apache-2.0
// Zoltan's partitions through parallel::Decomposition and parallel::migrate: every point ends on
// exactly one rank, the one owner() names, with its fields, and the ranks hold equal shares.
#include "parallel/Decomposition.hpp"
#include "parallel/Halo.hpp"

#include "Points.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace sluice::parallel {
namespace {

template <int Dim>
void partitionAndMigrate(const std::string& method) {
    SCOPED_TRACE(method + " in " + std::to_string(Dim) + "D");
    const Communicator comm;
    constexpr long side = Dim == 2 ? 60 : 16;
    auto p = test::slice<Dim>(comm, side);
    std::vector<double> value(p.id.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
        value[i] = std::sin(static_cast<double>(p.id[i])); // travels with its point
    }
    Decomposition decomposition(comm, Dim, method);
    const auto destination = decomposition.partition(
        {p.position.data()->data(), p.position.size() * static_cast<std::size_t>(Dim)});
    ASSERT_EQ(destination.size(), p.id.size());
    const std::size_t n = migrate(comm, destination, p.position, p.id, value);
    ASSERT_EQ(n, p.id.size());
    ASSERT_EQ(p.position.size(), n);

    // Every point once.
    auto all = test::gatherIds(comm, p.id);
    ASSERT_EQ(static_cast<long>(all.size()), test::pointCount<Dim>(side));
    std::sort(all.begin(), all.end());
    for (std::size_t g = 0; g < all.size(); ++g) {
        ASSERT_EQ(all[g], static_cast<std::int64_t>(g));
    }
    // Where owner() says, with its fields.
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_EQ(decomposition.owner(p.position[i].data()), comm.rank()) << "point " << p.id[i];
        EXPECT_EQ(p.position[i], (test::latticePoint<Dim>(p.id[i], side)));
        EXPECT_EQ(value[i], std::sin(static_cast<double>(p.id[i])));
    }
    // Balanced: Zoltan's tolerance is 2 %, and a lattice plane a cut meets goes to one side.
    const double mean = static_cast<double>(all.size()) / comm.size();
    const double plane = Dim == 2 ? side : side * side;
    const double largest = comm.max(static_cast<double>(n));
    if (comm.isMaster()) {
        std::printf("%s %dD on %d ranks: largest %g, mean %g\n", method.c_str(), Dim, comm.size(),
                    largest, mean);
    }
    EXPECT_LE(largest, 1.02 * mean + plane);
}

TEST(Decomposition, EveryPointEndsOnTheRankThatOwnsItsPlace) {
    for (const std::string method : {"rcb", "rib", "hsfc"}) {
        partitionAndMigrate<2>(method);
        partitionAndMigrate<3>(method);
    }
}

TEST(Decomposition, AnUnknownMethodIsRefused) {
    const Communicator comm;
    EXPECT_FALSE(Decomposition::knowsMethod("scotch"));
    EXPECT_THROW(Decomposition(comm, 2, "scotch"), std::invalid_argument);
}

TEST(Decomposition, ThePartsTileSpace) {
    // Points anywhere, far outside the partitioned ones too, have exactly one owner, and a box
    // over everything touches every rank.
    const Communicator comm;
    auto p = test::slice<2>(comm, 40);
    Decomposition decomposition(comm, 2, "rcb");
    decomposition.partition({p.position.data()->data(), 2 * p.position.size()});
    for (const double x : {-1e6, -3.0, 0.5, 17.2, 39.0, 1e6}) {
        for (const double y : {-1e6, 0.0, 20.5, 1e6}) {
            const double point[2] = {x, y};
            const int owner = decomposition.owner(point);
            EXPECT_GE(owner, 0);
            EXPECT_LT(owner, comm.size());
        }
    }
    std::vector<int> ranks;
    const double lo[2] = {-1e6, -1e6}, hi[2] = {1e6, 1e6};
    decomposition.ranksTouching(lo, hi, ranks);
    EXPECT_EQ(static_cast<int>(ranks.size()), comm.size());
}

} // namespace
} // namespace sluice::parallel
