// SPDX-License-Identifier: Apache-2.0
#pragma once
// runSolver: what a solver application's main() does — read the case, build the solver, run
// the time loop — so that wcsphSolver and iisphSolver share every line of it.

#include "io/SphDict.hpp"
#include "solvers/common/CaseSetup.hpp"
#include "solvers/common/StepSolver.hpp"

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

namespace sluice::solvers {

using SolverFactory = std::function<std::unique_ptr<StepSolver>(
    const std::filesystem::path& caseDir, const io::SphDict& sph, std::ostream& log,
    const SetupMode& mode)>;

/// Runs the case with the solver named `solver` ("wcsph"); returns the exit status.
int runSolver(const std::filesystem::path& caseDir, const std::string& solver,
              const SolverFactory& create);

} // namespace sluice::solvers
