// SPDX-License-Identifier: Apache-2.0
#pragma once
// The time loop every solver application shares: steps to endTime, shortens the step to land
// exactly on write times (multiples of writeInterval from t = 0), writes time directories and
// the .pvd, prints the case format's log block (OpenFOAM's layout, doc/case-format.md) every
// logInterval steps and the last, and progress every few seconds,
// writes the current state on SIGINT/SIGTERM, and on a blow-up writes the last good state.
//
// Exit codes: 0 finished, 2 blown up, 128 + signal number after SIGINT/SIGTERM.

#include "solvers/common/StepSolver.hpp"

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>

namespace sluice::solvers {

struct RunSettings {
    double endTime = 1.0;          ///< [s]
    double writeInterval = 0.05;   ///< [s]
    double progressInterval = 5.0; ///< wall-clock seconds between progress lines
    long logInterval = 1; ///< print the log block of every Nth step and of the last; 0: none
    bool writeTimeDirectories = true; ///< false: write nothing (tests that only observe)
    /// Called after every step with the new time and whether it is a write time.
    std::function<void(double time, bool writeTime)> observer;
};

int runTimeLoop(StepSolver& solver, const RunSettings& settings,
                const std::filesystem::path& caseDir, std::ostream& log);

} // namespace sluice::solvers
