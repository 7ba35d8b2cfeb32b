// SPDX-License-Identifier: Apache-2.0
// The allowed region and the removal of what leaves it (solvers/common/Outflow.hpp), and the
// leak check that tells a particle through a wall from one over an open side
// (solvers/common/Diagnostics.hpp, WallLeaks).

#include "kernels/WendlandC2.hpp"
#include "solvers/common/Diagnostics.hpp"
#include "solvers/common/Outflow.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

using namespace sluice;
using Vec2 = Eigen::Vector2d;
using Outflow2 = solvers::Outflow<2>;

namespace {

/// Fluid particles on [0, 1] x [0, 0.5] (spacing 0.25) and two wall particles below it.
particles::ParticleSet<2> tank() {
    particles::ParticleSet<2> set;
    std::int64_t id = 0;
    for (int i = 0; i <= 4; ++i) {
        for (int j = 0; j <= 2; ++j) {
            set.add(Vec2(0.25 * i, 0.25 * j), Vec2::Zero(), 1000.0, 0.0, 2.0,
                    particles::Kind::fluid, id++);
        }
    }
    set.add(Vec2(0.0, -0.25), Vec2::Zero(), 1000.0, 0.0, 2.0, particles::Kind::wall, id++);
    set.add(Vec2(1.0, -0.25), Vec2::Zero(), 1000.0, 0.0, 2.0, particles::Kind::wall, id++);
    return set;
}

std::filesystem::path scratchCase(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("sluiceOutflow_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

} // namespace

TEST(Outflow, WithoutADomainTheRegionIsTheStartBoxWithHalfItsSizeAndThreeSupportsAround) {
    const auto set = tank(); // the box [0, 1] x [-0.25, 0.5]
    const Outflow2 outflow(set, 0.0, {}, 0.1, std::nullopt, false);
    EXPECT_NEAR(outflow.region().min.x(), 0.0 - 0.5 - 0.3, 1e-12);
    EXPECT_NEAR(outflow.region().max.x(), 1.0 + 0.5 + 0.3, 1e-12);
    EXPECT_NEAR(outflow.region().min.y(), -0.25 - 0.375 - 0.3, 1e-12);
    EXPECT_NEAR(outflow.region().max.y(), 0.5 + 0.375 + 0.3, 1e-12);
}

TEST(Outflow, WithADomainTheRegionIsTheDomainAndThreeSupportsAlongItsOpenDirections) {
    const auto set = tank();
    particles::PeriodicDomain<2> domain{Vec2(-1.0, -1.0), Vec2(2.0, 3.0), {true, false}};
    const Outflow2 outflow(set, 0.0, {}, 0.1, domain, false);
    EXPECT_LT(outflow.region().min.x(), -1e300); // periodic: no bound
    EXPECT_GT(outflow.region().max.x(), 1e300);
    EXPECT_NEAR(outflow.region().min.y(), -1.3, 1e-12);
    EXPECT_NEAR(outflow.region().max.y(), 3.3, 1e-12);
}

TEST(Outflow, ARestartKeepsTheRegionAndTotalsItsStartFileRecords) {
    auto set = tank();
    Outflow2 first(set, 0.0, {}, 0.1, std::nullopt, false);
    set.position[14] = Vec2(0.5, 10.0); // far above
    ASSERT_TRUE(first.remove(set, 0.5));
    io::Extras written;
    first.addTo(written, first.totals());

    // The restart's particles have moved: the rule would give another region; the record wins.
    auto later = tank();
    for (auto& x : later.position) {
        x.y() += 3.0;
    }
    const Outflow2 restarted(later, 0.5, written, 0.1, std::nullopt, true);
    EXPECT_EQ(restarted.region().min, first.region().min);
    EXPECT_EQ(restarted.region().max, first.region().max);
    EXPECT_EQ(restarted.totals().count, 1);
    EXPECT_DOUBLE_EQ(restarted.totals().mass, 2.0);
    const auto rule = Outflow2::ruleRegion(later, 0.1, std::nullopt);
    EXPECT_GT((rule.max - restarted.region().max).norm(), 1.0); // the record did matter
}

TEST(Outflow, OnlyFluidParticlesOutsideWithAFiniteStateAreRemovedAndEachIsRecorded) {
    const auto dir = scratchCase("remove");
    auto set = tank();
    Outflow2 outflow(set, 0.25, {}, 0.1, std::nullopt, false, dir);
    EXPECT_FALSE(outflow.remove(set, 0.3)); // all inside: nothing
    EXPECT_FALSE(outflow.stepWarning());
    EXPECT_FALSE(std::filesystem::exists(dir / "postProcessing/removedParticles/0.25"));

    set.position[3] = Vec2(0.5, 2.0);          // fluid id 3, above the top
    set.position[7] = Vec2(-4.0, 0.0);         // fluid id 7, far left
    set.position[15] = Vec2(0.0, -9.0);        // a wall particle out: stays
    set.position[9] = Vec2(std::nan(""), 9.0); // not finite: a blow-up, stays
    const auto kept = outflow.remove(set, 0.3);
    ASSERT_TRUE(kept);
    EXPECT_EQ(kept->size(), set.size() - 2);
    for (const auto i : *kept) {
        EXPECT_NE(set.id[i], 3);
        EXPECT_NE(set.id[i], 7);
    }
    EXPECT_EQ(outflow.totals().count, 2);
    EXPECT_DOUBLE_EQ(outflow.totals().mass, 4.0);
    ASSERT_TRUE(outflow.stepWarning());
    EXPECT_NE(outflow.stepWarning()->message.find("id 3 at (0.5, 2) m, beyond ymax"),
              std::string::npos)
        << outflow.stepWarning()->message;
    EXPECT_NE(outflow.stepWarning()->message.find("id 7"), std::string::npos);

    std::ifstream file(dir / "postProcessing/removedParticles/0.25/removedParticles.dat");
    std::string line;
    int rows = 0;
    std::string columns;
    while (std::getline(file, line)) {
        if (line.rfind("# Time", 0) == 0) {
            columns = line;
        } else if (!line.empty() && line[0] != '#') {
            ++rows;
        }
    }
    EXPECT_EQ(rows, 2);
    EXPECT_EQ(columns, "# Time id x y Ux Uy mass");

    set.keep(*kept);
    EXPECT_TRUE(set.consistent());
    EXPECT_FALSE(outflow.remove(set, 0.4)); // the NaN one is not an outflow
    EXPECT_FALSE(outflow.stepWarning());    // the warning is the step's
    EXPECT_EQ(outflow.totals().count, 2);
    std::filesystem::remove_all(dir);
}

TEST(Outflow, AFreshRunClearsAnEarlierRunsRemovals) {
    const auto dir = scratchCase("fresh");
    std::filesystem::create_directories(dir / "postProcessing/removedParticles/0");
    std::ofstream(dir / "postProcessing/removedParticles/0/removedParticles.dat") << "0.1 5\n";
    const auto set = tank();
    const Outflow2 outflow(set, 0.0, {}, 0.1, std::nullopt, false, dir);
    EXPECT_FALSE(std::filesystem::exists(dir / "postProcessing/removedParticles"));
    std::filesystem::remove_all(dir);
}

namespace {

/// A flat wall of `layers` rows of wall particles below y = 0 (spacing dx, on x in [-L, L]),
/// and one fluid particle at `probe`.
particles::ParticleSet<2> wallWithProbe(double dx, int layers, const Vec2& probe) {
    particles::ParticleSet<2> set;
    std::int64_t id = 0;
    set.add(probe, Vec2::Zero(), 1000.0, 0.0, 1.0, particles::Kind::fluid, id++);
    for (int i = -10; i <= 10; ++i) {
        for (int j = 0; j < layers; ++j) {
            set.add(Vec2(dx * i, -dx * (0.5 + j)), Vec2::Zero(), 1000.0, 0.0, 1.0,
                    particles::Kind::wall, id++);
        }
    }
    return set;
}

double fractionAt(const Vec2& probe, int layers = 3) {
    const double dx = 0.01;
    const kernels::WendlandC2<2> W(1.3 * dx);
    const solvers::WallLeaks<2, kernels::WendlandC2<2>> leaks(W, dx);
    const auto set = wallWithProbe(dx, layers, probe);
    particles::NeighbourSearch<2> search(W.supportRadius());
    search.findNeighbours(set.position, set.kind);
    return leaks.wallFraction(set, search, 0);
}

} // namespace

TEST(WallLeaks, TheWallFractionIsAHalfOnTheSurfaceAndGrowsIntoTheWall) {
    const double dx = 0.01;
    const double resting = fractionAt(Vec2(0.0, 0.5 * dx));
    const double surface = fractionAt(Vec2(0.0, 0.0));
    const double firstLayer = fractionAt(Vec2(0.0, -0.5 * dx));
    const double spacingIn = fractionAt(Vec2(0.0, -1.0 * dx));
    const double deeper = fractionAt(Vec2(0.0, -1.2 * dx), 4);
    const kernels::WendlandC2<2> W(1.3 * dx);
    const double limit = solvers::WallLeaks<2, kernels::WendlandC2<2>>(W, dx).limit();
    EXPECT_GT(resting, 0.15);
    EXPECT_LT(resting, 0.35);
    EXPECT_NEAR(surface, 0.5, 0.03);
    EXPECT_LT(resting, surface);
    EXPECT_LT(surface, firstLayer);
    EXPECT_LT(firstLayer, limit);        // pressed onto the first layer: not yet a leak
    EXPECT_NEAR(spacingIn, limit, 1e-3); // the limit is the fraction a spacing in
    EXPECT_GT(deeper, limit);
    EXPECT_NEAR(limit, 0.932, 0.001); // Wendland C2 at h / dx 1.3, in 2D
}

// diagnoseFluid keeps which fluid particles have a wall in their lists from one listing to the
// next: a particle that was far from the wall at one listing and inside it at the next is
// found, by the same leaks object and the same search.
TEST(WallLeaks, TheParticlesNearAWallAreMarkedAgainAtEachListing) {
    const double dx = 0.01;
    const kernels::WendlandC2<2> W(1.3 * dx);
    const solvers::WallLeaks<2, kernels::WendlandC2<2>> leaks(W, dx);
    auto set = wallWithProbe(dx, 4, Vec2(0.3 * dx, 10.0 * dx));
    particles::NeighbourSearch<2> search(W.supportRadius());
    search.findNeighbours(set.position, set.kind);
    EXPECT_FALSE(solvers::diagnoseFluid(set, 1000.0, leaks, search));
    EXPECT_FALSE(leaks.nearWall(0)); // no wall in its list
    set.position[0] = Vec2(0.3 * dx, -1.5 * dx);
    search.findNeighbours(set.position, set.kind);
    const auto bad = solvers::diagnoseFluid(set, 1000.0, leaks, search);
    ASSERT_TRUE(bad);
    EXPECT_NE(bad->find("particle id 0 at (0.003, -0.015) m: it is inside a wall"),
              std::string::npos)
        << *bad;
    EXPECT_TRUE(leaks.nearWall(0));
}

TEST(WallLeaks, AParticleInsideAWallIsABlowUpAndOneRestingOnItIsNot) {
    const double dx = 0.01;
    const kernels::WendlandC2<2> W(1.3 * dx);
    const solvers::WallLeaks<2, kernels::WendlandC2<2>> leaks(W, dx);
    for (const double y : {0.5 * dx, -1.5 * dx}) {
        const auto set = wallWithProbe(dx, 4, Vec2(0.3 * dx, y));
        particles::NeighbourSearch<2> search(W.supportRadius());
        search.findNeighbours(set.position, set.kind);
        const auto bad = solvers::diagnoseFluid(set, 1000.0, leaks, search);
        if (y > 0.0) {
            EXPECT_FALSE(bad) << *bad;
        } else {
            ASSERT_TRUE(bad);
            EXPECT_NE(bad->find("particle id 0 at (0.003, -0.015) m: it is inside a wall"),
                      std::string::npos)
                << *bad;
        }
    }
}
