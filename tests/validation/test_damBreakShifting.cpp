// SPDX-License-Identifier: Apache-2.0
// The dam-break tutorials (wcsph/damBreak2D, iisph/damBreak2D) with particle shifting on
// (particleShifting: sun), against Martin & Moyce (1952) as in test_wcsphDamBreak.cpp: the
// surge front within 5 % RMS over T in [1, 3] (one shift of T of at most 0.2 for the gate) and
// the column height within 5 % over tau in [0.5, 2.5]. The shift must leave the free surface
// where it is: the front and the column are surface measures. Measured (this test's particle
// measure, DamBreak.hpp): WCSPH front 2.61 %, column 4.81 %; IISPH (whose shift takes
// U_max dt / (2h) for its Mach number) 4.24 % and 4.10 %.

#include "DamBreak.hpp"
#include "ValidationCase.hpp"
#include "kernels/WendlandC2.hpp"
#include "solvers/iisph/IisphSolver.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

using namespace sluice;

namespace {

template <class Solver>
void followsMartinMoyceWithShifting(const std::string& solverName) {
    validation::ValidationCase c(solverName + "/damBreak2D", "dambreak_shifting_" + solverName);
    c.set("system/sphDict", "particleShifting", "{model: sun}");
    c.generate<2>();
    std::stringstream log;
    Solver solver(c.load<2>(solverName), log);
    int rc = 0;
    const auto e = validation::runDamBreak(solver, log, rc);
    ASSERT_EQ(rc, 0) << log.str();
    std::printf("%s damBreak2D with particle shifting: surge front RMS error %.2f %% unshifted, "
                "%.2f %% with T shifted by %.2f; column height max error %.2f %% (%+.2f %% at tau "
                "%.2f)\n",
                solverName.c_str(), 100.0 * e.frontUnshifted, 100.0 * e.front, e.shift,
                100.0 * e.column(), 100.0 * e.columnSigned, e.columnTau);
    EXPECT_LT(e.front, 0.05);
    EXPECT_LE(e.shift, 0.2);
    EXPECT_LT(e.column(), 0.05);
}

} // namespace

TEST(DamBreakWithShifting, WcsphFollowsMartinMoyce) {
    followsMartinMoyceWithShifting<wcsph::WcsphSolver<2, kernels::WendlandC2<2>>>("wcsph");
}

TEST(DamBreakWithShifting, IisphFollowsMartinMoyce) {
    followsMartinMoyceWithShifting<iisph::IisphSolver<2, kernels::WendlandC2<2>>>("iisph");
}
