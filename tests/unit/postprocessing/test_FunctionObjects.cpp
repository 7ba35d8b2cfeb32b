// SPDX-License-Identifier: Apache-2.0
// Function objects on made-up particle sets with exact answers: probes interpolate a linear
// field exactly inside the fluid and give nan far from it; surgeFront ignores a drop thrown
// ahead of the body; summary adds up what it should; an unknown type lists the valid ones.

#include "kernels/WendlandC2.hpp"
#include "postprocessing/FunctionObjectTypes.hpp"
#include "postprocessing/FunctionObjects.hpp"
#include "postprocessing/Probes.hpp"
#include "postprocessing/Summary.hpp"
#include "postprocessing/SurgeFront.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

using namespace sluice;
using namespace sluice::postprocessing;

namespace {

constexpr double dx = 0.01;

/// A 20 x 10 block of fluid at x, y in [0, 0.2] x [0, 0.1], pressure 1000 + 500 x + 200 y.
particles::ParticleSet<2> block() {
    particles::ParticleSet<2> set;
    std::int64_t id = 0;
    for (int j = 0; j < 10; ++j) {
        for (int i = 0; i < 20; ++i) {
            const Eigen::Vector2d x((i + 0.5) * dx, (j + 0.5) * dx);
            set.add(x, Eigen::Vector2d(1.0, 2.0), 1000.0, 1000 + 500 * x.x() + 200 * x.y(),
                    1000 * dx * dx, particles::Kind::fluid, id++);
        }
    }
    return set;
}

Physics<2> physics() {
    const kernels::WendlandC2<2> W(1.3 * dx);
    Physics<2> p;
    p.W = [W](double r) { return W.W(r); };
    p.F = [W](double r) { return W.F(r); };
    p.supportRadius = W.supportRadius();
    p.dx = dx;
    p.gravity = Eigen::Vector2d(0, -9.81);
    return p;
}

template <class Object>
std::vector<std::vector<double>> evaluate(const std::string& yaml,
                                          const particles::ParticleSet<2>& set) {
    const auto dict = core::Dictionary::fromString(yaml, "test");
    const std::vector<io::RegionRange> regions;
    const auto p = physics();
    const Object object(Setup<2>{dict, regions, p});
    particles::NeighbourSearch<2> search(p.supportRadius);
    search.build(set.position);
    return object.evaluate(FieldContext<2>{set, search, p});
}

} // namespace

TEST(Probes, ShepardInterpolationIsExactForAConstantAndNanFarAway) {
    const auto set = block();
    const auto rows = evaluate<Probes<2>>(
        "type: probes\nfields: [pressure, velocity]\npoints: [[0.1, 0.05], [0.5, 0.5]]\n", set);
    ASSERT_EQ(rows.size(), 2u);
    // Inside, on a uniform lattice, the symmetric kernel sum reproduces a linear field.
    EXPECT_NEAR(rows[0][0], 1000 + 500 * 0.1 + 200 * 0.05, 1e-9);
    EXPECT_TRUE(std::isnan(rows[0][1])) << "a point far from the fluid must read nan";
    EXPECT_NEAR(rows[1][0], 1.0, 1e-12); // velocity, constant: exact anywhere near the fluid
    EXPECT_NEAR(rows[1][1], 2.0, 1e-12);
    EXPECT_EQ(rows[1][2], 0.0); // z in 2D
    EXPECT_TRUE(std::isnan(rows[1][3]));
}

TEST(SurgeFront, TheLargestConnectedBodyDecidesNotADropAhead) {
    auto set = block();
    set.add(Eigen::Vector2d(0.5, 0.005), Eigen::Vector2d::Zero(), 1000, 0, 1000 * dx * dx,
            particles::Kind::fluid, 1000);
    const auto rows = evaluate<SurgeFront<2>>("type: surgeFront\ndirection: [1, 0]\n", set);
    EXPECT_NEAR(rows[0][0], 0.2, 1e-12); // the last column's centre 0.195 plus dx / 2
    EXPECT_NEAR(rows[0][1], 200.0 / 201.0, 1e-12);
}

TEST(Summary, AddsUpMassAndKineticEnergy) {
    const auto set = block();
    const auto rows = evaluate<Summary<2>>("type: summary\n", set);
    EXPECT_NEAR(rows[0][0], 200 * 0.5 * 0.1 * 5.0, 1e-9); // 1/2 m |v|^2, |v|^2 = 5
    EXPECT_NEAR(rows[0][1], 200 * 0.1, 1e-12);
    EXPECT_EQ(rows[0][4], 200);
}

TEST(FunctionObjectTypes, AnUnknownTypeListsTheValidOnes) {
    using Types = FunctionObjectCatalogue<2>;
    EXPECT_TRUE(Types::contains("probes"));
    const std::string message = Types::unknownNameMessage("function object type", "probe");
    EXPECT_NE(message.find("forces, freeSurfaceGauge, probes, summary, surgeFront, wallPressure"),
              std::string::npos)
        << message;
}

TEST(WallPressure, ANormalThatIsNotAUnitVectorIsAWarning) {
    const auto set = block();
    testing::internal::CaptureStderr();
    const auto rows = evaluate<WallPressure<2>>(
        "type: wallPressure\npoints: [[0.1, 0.05]]\nnormal: [0, 2]\nradius: 0.01\n", set);
    const std::string warnings = testing::internal::GetCapturedStderr();
    EXPECT_NE(warnings.find("test:3: key 'normal': [0, 2] is not a unit vector (length 2); the "
                            "sensor uses its direction"),
              std::string::npos)
        << warnings;
    // ... and measures as with [0, 1].
    const auto unit = evaluate<WallPressure<2>>(
        "type: wallPressure\npoints: [[0.1, 0.05]]\nnormal: [0, 1]\nradius: 0.01\n", set);
    EXPECT_EQ(rows, unit);
    testing::internal::CaptureStderr();
    evaluate<WallPressure<2>>(
        "type: wallPressure\npoints: [[0.1, 0.05]]\nnormal: [0, 1]\nradius: 0.01\n", set);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(FunctionObjectOutput, ARestartDropsLaterRowsAndARowAKillCutShort) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "sluiceClearLaterOutput" / "run";
    fs::remove_all(dir.parent_path());
    fs::create_directories(dir / "0");
    fs::create_directories(dir / "0.5");
    std::ofstream(dir / "0" / "summary.dat") << "# Time mass\n0.1 1\n0.2 1\n0.3 1\n0.4 1";
    std::ofstream(dir / "0.5" / "summary.dat") << "# Time mass\n0.6 1\n";
    clearLaterOutput(dir, 0.35, true);     // a restart from 0.35
    EXPECT_FALSE(fs::exists(dir / "0.5")); // a start-time directory from 0.35 on
    std::ifstream in(dir / "0" / "summary.dat");
    const std::string kept((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(kept, "# Time mass\n0.1 1\n0.2 1\n0.3 1\n");

    // The same file cut short inside a row before the restart time: that row goes too.
    std::ofstream(dir / "0" / "summary.dat") << "# Time mass\n0.1 1\n0.2 1\n0.3";
    clearLaterOutput(dir, 0.35, true);
    std::ifstream again(dir / "0" / "summary.dat");
    const std::string trimmed((std::istreambuf_iterator<char>(again)),
                              std::istreambuf_iterator<char>());
    EXPECT_EQ(trimmed, "# Time mass\n0.1 1\n0.2 1\n");

    clearLaterOutput(dir, 0.0, false); // a fresh run
    EXPECT_FALSE(fs::exists(dir));
    fs::remove_all(dir.parent_path());
}
