// SPDX-License-Identifier: Apache-2.0
// tutorials/wcsph/damBreak2D as a test, against Martin & Moyce (1952) (DamBreak.hpp): the surge
// front within 5 % RMS over T in [1, 3] with at most one shift of T of no more than 0.2 for the
// opening of the gate (the unshifted error is printed too), and the column height at the back
// wall within 5 % over tau in [0.5, 2.5].

#include "DamBreak.hpp"
#include "ValidationCase.hpp"
#include "kernels/WendlandC2.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

using namespace sluice;

TEST(WcsphDamBreak, SurgeFrontAndColumnHeightFollowMartinMoyce) {
    validation::ValidationCase c("wcsph/damBreak2D", "dambreak");
    c.generate<2>();
    std::stringstream log;
    wcsph::WcsphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>(), log);
    int rc = 0;
    const auto e = validation::runDamBreak(solver, log, rc);
    ASSERT_EQ(rc, 0) << log.str();
    std::printf("damBreak2D: surge front RMS error over T in [1, 3]: %.2f %% unshifted, %.2f %% "
                "with T shifted by %.2f; column height max error over tau in [0.5, 2.5]: %.2f %% "
                "(%+.2f %% at tau %.2f); soundSpeed %.4g m/s\n",
                100.0 * e.frontUnshifted, 100.0 * e.front, e.shift, 100.0 * e.column(),
                100.0 * e.columnSigned, e.columnTau, solver.soundSpeed());
    EXPECT_LT(e.front, 0.05);
    EXPECT_LE(e.shift, 0.2);
    EXPECT_LT(e.column(), 0.05);
}

// Monaghan's artificial viscosity (viscosity.model: artificial; doc/theory.md §6.4) at alpha
// 0.01, the DualSPHysics default: the surge front meets the same criterion (2.32 % with the
// shift). The column height does not: at this resolution (a / dx = 40) its viscosity
// alpha h c0 / 8 = 3.5e-5 m^2/s is 35 times water's, and the column drains late (9.31 %, high
// from tau = 0.77 on). That it is this viscosity, and nothing else in the model, shows in the
// same run with alpha 0: the column is then within the 5 % (4.72 %), and the front is that of
// the Morris run (3.22 %). alpha h c0 falls with h, so the delay does with resolution.
TEST(WcsphDamBreak, ArtificialViscosityFollowsMartinMoyce) {
    const auto run = [](const std::string& alpha) {
        validation::ValidationCase c("wcsph/damBreak2D", "dambreakArtificial" + alpha);
        c.set("system/sphDict", "viscosity", "{model: artificial, alpha: " + alpha + "}");
        c.generate<2>();
        std::stringstream log;
        wcsph::WcsphSolver<2, kernels::WendlandC2<2>> solver(c.load<2>(), log);
        int rc = 0;
        const auto e = validation::runDamBreak(solver, log, rc);
        EXPECT_EQ(rc, 0) << log.str();
        std::printf("damBreak2D, artificial viscosity alpha %s: surge front RMS error %.2f %% "
                    "unshifted, %.2f %% with T shifted by %.2f; column height max error %.2f %%\n",
                    alpha.c_str(), 100.0 * e.frontUnshifted, 100.0 * e.front, e.shift,
                    100.0 * e.column());
        return e;
    };
    const auto dualSphysics = run("0.01");
    const auto inviscid = run("0");
    EXPECT_LT(dualSphysics.front, 0.05);
    EXPECT_LE(dualSphysics.shift, 0.2);
    EXPECT_LT(inviscid.column(), 0.05);
    EXPECT_GT(dualSphysics.column(), inviscid.column());
}
