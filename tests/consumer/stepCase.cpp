// SPDX-License-Identifier: Apache-2.0
// stepCase <case> <steps>: a program of a downstream project using the installed Sluice
// libraries: it sets up the case's WCSPH solver and takes <steps> steps of its stable size,
// printing "Time = t" after each, which must be the solver application's own times.

#include "io/SphDict.hpp"
#include "solvers/common/CaseSetup.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

int main(int argc, char** argv) {
    using namespace sluice;
    if (argc != 3) {
        std::cerr << "usage: stepCase <case> <steps>\n";
        return 1;
    }
    try {
        const std::filesystem::path caseDir = argv[1];
        const int steps = std::stoi(argv[2]);
        const auto sph = io::readSphDict(caseDir / "system" / "sphDict");
        solvers::SetupMode mode;
        mode.checkOnly = true; // write nothing
        std::ostringstream banner;
        const auto solver = wcsph::createWcsphSolver(caseDir, sph, banner, mode);
        for (int i = 0; i < steps; ++i) {
            const double dt = solver->stableTimeStep();
            solver->advance(dt, solver->time() + dt);
            std::printf("Time = %.6g\n", solver->time());
        }
    } catch (const std::exception& e) {
        std::cerr << "Error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
