// tutorials/wcsph/damBreak2D as a test, against Martin & Moyce (1952), refdata/:
// - the surge front Z = x/a against T = t sqrt(2g/a) (Table 2) within 5 % RMS over T in [1, 3],
//   with at most one shift of T of no more than 0.2 for the opening of the gate (the unshifted
//   error is printed too); the front is the farthest fluid particle with at least 3 fluid
//   neighbours within the kernel support (no lone splashes);
// - the column height at the back wall h/(2a) against tau = t sqrt(g/a) (Table 6) within 5 %
//   over tau in [0.5, 2.5].

#include "RefData.hpp"
#include "ValidationCase.hpp"
#include "kernels/WendlandC2.hpp"
#include "particles/NeighbourSearch.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

using namespace sluice;

TEST(WcsphDamBreak, SurgeFrontAndColumnHeightFollowMartinMoyce) {
    validation::ValidationCase c("wcsph/damBreak2D", "dambreak");
    c.generate<2>();
    std::stringstream log;
    wcsph::WcsphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>(), log);
    const double a = 0.05715, g = 9.81, dx = a / 40.0;
    const double support = solver.kernel().supportRadius();

    std::vector<double> T{0.0}, Z{1.0}, tau{0.0}, height{1.0};
    const int rc = validation::run(solver, 0.2, 0.005, log, [&](double t, bool sample) {
        if (!sample) {
            return;
        }
        std::vector<Eigen::Vector2d> fluid;
        for (std::size_t i = 0; i < solver.particles().size(); ++i) {
            if (solver.particles().kindOf(i) == particles::Kind::fluid) {
                fluid.push_back(solver.particles().position[i]);
            }
        }
        particles::NeighbourSearch<2> search(support);
        search.findNeighbours(fluid);
        double front = 0.0, column = 0.0;
        for (std::size_t i = 0; i < fluid.size(); ++i) {
            if (search.neighbours(i).size() < 3) {
                continue; // a lone splash
            }
            front = std::max(front, fluid[i].x());
            if (fluid[i].x() < 2.0 * dx) {
                column = std::max(column, fluid[i].y());
            }
        }
        T.push_back(t * std::sqrt(2.0 * g / a));
        Z.push_back(front / a);
        tau.push_back(t * std::sqrt(g / a));
        height.push_back(column / (2.0 * a));
    });
    ASSERT_EQ(rc, 0) << log.str();

    auto table2 = validation::readRefData("dambreak2d_surge_front_martin_moyce1952_table2.csv");
    const auto& Tm = table2["T_ocellaris"];
    const auto& Zm = table2["Z_ocellaris"];
    const auto frontError = [&](double shift) {
        double sum = 0.0;
        int n = 0;
        for (std::size_t i = 0; i < Tm.size(); ++i) {
            if (Tm[i] >= 1.0 && Tm[i] <= 3.0) {
                const double z = validation::interpolate(T, Z, Tm[i] - shift);
                sum += std::pow((z - Zm[i]) / Zm[i], 2);
                ++n;
            }
        }
        return std::sqrt(sum / n);
    };
    double bestShift = 0.0;
    double best = frontError(0.0);
    for (int k = 1; k <= 20; ++k) {
        const double e = frontError(0.01 * k);
        if (e < best) {
            best = e;
            bestShift = 0.01 * k;
        }
    }

    auto table6 = validation::readRefData("dambreak2d_column_height_martin_moyce1952_table6.csv");
    double columnError = 0.0;
    for (std::size_t i = 0; i < table6["tau"].size(); ++i) {
        const double t = table6["tau"][i];
        if (t >= 0.5 && t <= 2.5) {
            const double h = validation::interpolate(tau, height, t);
            columnError = std::max(columnError, std::abs(h - table6["eta"][i]) / table6["eta"][i]);
        }
    }
    std::printf("damBreak2D: surge front RMS error over T in [1, 3]: %.2f %% unshifted, %.2f %% "
                "with T shifted by %.2f; column height max error over tau in [0.5, 2.5]: %.2f %%; "
                "soundSpeed %.4g m/s\n",
                100.0 * frontError(0.0), 100.0 * best, bestShift, 100.0 * columnError,
                solver.soundSpeed());
    EXPECT_LT(best, 0.05);
    EXPECT_LE(bestShift, 0.2);
    EXPECT_LT(columnError, 0.05);
}
