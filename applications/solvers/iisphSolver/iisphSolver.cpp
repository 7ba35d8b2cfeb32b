// SPDX-License-Identifier: Apache-2.0
// iisphSolver: implicit incompressible SPH on a Sluice case (src/solvers/iisph/IisphSolver.hpp).

#include "solvers/iisph/IisphSolver.hpp"
#include "core/Application.hpp"
#include "solvers/common/runSolver.hpp"

int main(int argc, char** argv) {
    using namespace sluice;
    return core::runApplication(
        "iisphSolver",
        "Implicit incompressible SPH: runs the case to time.endTime of system/sphDict.", argc, argv,
        [](const core::Arguments& args) {
            return solvers::runSolver(args.caseDir, "iisph", iisph::createIisphSolver);
        });
}
