// SPDX-License-Identifier: Apache-2.0
// wcsphSolver: weakly compressible SPH on a Sluice case (src/solvers/wcsph/WcsphSolver.hpp).

#include "solvers/wcsph/WcsphSolver.hpp"
#include "core/Application.hpp"
#include "solvers/common/runSolver.hpp"

int main(int argc, char** argv) {
    using namespace sluice;
    return core::runApplication(
        "wcsphSolver", "Weakly compressible SPH: runs the case to time.endTime of system/sphDict.",
        argc, argv, [](const core::Arguments& args) {
            return solvers::runSolver(args.caseDir, "wcsph", wcsph::createWcsphSolver);
        });
}
