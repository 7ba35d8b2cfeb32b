// SPDX-License-Identifier: Apache-2.0
#include "runSolver.hpp"

#include "solvers/common/CaseSetup.hpp"
#include "solvers/common/RunLoop.hpp"

#include <iostream>

namespace sluice::solvers {

int runSolver(const std::filesystem::path& caseDir, const std::string& solver,
              const SolverFactory& create) {
    const io::SphDict sph = readSolverDict(caseDir, solver);
    auto stepper = create(caseDir, sph, std::cout, SetupMode{});
    RunSettings settings;
    settings.endTime = sph.time.endTime;
    settings.writeInterval = sph.time.writeInterval;
    settings.logInterval = sph.time.logInterval;
    return runTimeLoop(*stepper, settings, caseDir, std::cout);
}

} // namespace sluice::solvers
