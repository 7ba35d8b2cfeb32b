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
/// `parallel`: on the MPI ranks of mpirun (MPI started).
int runSolver(const std::filesystem::path& caseDir, const std::string& solver,
              const SolverFactory& create, bool parallel = false);

/// A solver application's main(): its options (-parallel besides the common ones), MPI
/// started for -parallel, with rank 0 alone printing (the banner, the log, the messages),
/// then runSolver. `parallelRuns`: whether the solver runs in parallel yet.
int solverMain(const std::string& application, const std::string& purpose, int argc, char** argv,
               const std::string& solver, const SolverFactory& create, bool parallelRuns);

} // namespace sluice::solvers
