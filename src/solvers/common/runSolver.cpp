// SPDX-License-Identifier: Apache-2.0
#include "runSolver.hpp"

#include "core/Application.hpp"
#include "core/InputError.hpp"
#include "parallel/Communicator.hpp"
#include "solvers/common/CaseSetup.hpp"
#include "solvers/common/RunLoop.hpp"

#include <algorithm>
#include <iostream>
#include <optional>
#include <streambuf>

namespace sluice::solvers {

int runSolver(const std::filesystem::path& caseDir, const std::string& solver,
              const SolverFactory& create, bool parallel) {
    const io::SphDict sph = readSolverDict(caseDir, solver);
    SetupMode mode;
    mode.parallel = parallel;
    auto stepper = create(caseDir, sph, std::cout, mode);
    RunSettings settings;
    settings.endTime = sph.time.endTime;
    settings.writeInterval = sph.time.writeInterval;
    settings.logInterval = sph.time.logInterval;
    return runTimeLoop(*stepper, settings, caseDir, std::cout);
}

namespace {

/// Where the other ranks' std::cout and std::cerr go.
class Discard : public std::streambuf {
protected:
    int overflow(int c) override { return c; }
};

} // namespace

int solverMain(const std::string& application, const std::string& purpose, int argc, char** argv,
               const std::string& solver, const SolverFactory& create, bool parallelRuns) {
    const bool parallel = std::any_of(argv + 1, argv + argc,
                                      [](const char* a) { return std::string(a) == "-parallel"; });
    std::optional<parallel::MpiSession> mpi;
    Discard discard;
    std::streambuf* out = nullptr;
    std::streambuf* err = nullptr;
    if (parallel) {
        mpi.emplace(argc, argv);
        const parallel::Communicator comm;
        core::setProcessCount(comm.size());
        if (!comm.isMaster()) {
            out = std::cout.rdbuf(&discard);
            err = std::cerr.rdbuf(&discard);
        }
    }
    const int status = core::runApplication(
        application, purpose, argc, argv,
        [&](const core::Arguments& args) {
            if (parallel && !parallelRuns) {
                throw core::InputError("", 0, "",
                                       application + " -parallel: this solver does not run in "
                                                     "parallel yet; run it without -parallel");
            }
            return runSolver(args.caseDir, solver, create, parallel);
        },
        {{"-parallel", "",
          "run on the ranks of mpirun (mpirun -np N " + application +
              " -parallel), decomposed by Zoltan as system/decomposeDict says"}});
    if (out) {
        std::cout.rdbuf(out);
        std::cerr.rdbuf(err);
    }
    return status;
}

} // namespace sluice::solvers
