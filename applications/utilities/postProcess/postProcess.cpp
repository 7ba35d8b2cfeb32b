// SPDX-License-Identifier: Apache-2.0
// postProcess: runs a function object of system/sphDict on the time directories a run has
// already written, as OpenFOAM's `postProcess -func` does, so that measuring something new does
// not mean running again. For each selected time the case's solver is set up on that time's
// state exactly as a restart from it would be (solvers/common/createSolver.hpp: the same
// kernel, models, wall treatment and pair term, so `forces` is the force the run applied), the
// one function object is evaluated there, and nothing else is written. The rows go to
// postProcessing/<name>/<first selected time>/ (that directory anew), one row per time.
//
//   postProcess -func floor                      every time directory
//   postProcess -func gauges -time 0.2:0.5       times 0.2 to 0.5, bounds included
//   postProcess -func front -latestTime          the newest only

#include "core/Application.hpp"
#include "core/Strings.hpp"
#include "core/Time.hpp"
#include "io/SphDict.hpp"
#include "solvers/iisph/IisphSolver.hpp"
#include "solvers/wcsph/WcsphSolver.hpp"

#include <iostream>
#include <sstream>

using namespace sluice;

int main(int argc, char** argv) {
    return core::runApplication(
        "postProcess",
        "Runs the function object -func <name> of system/sphDict's functions on the time "
        "directories already written, into postProcessing/<name>/<first time>/.",
        argc, argv,
        [](const core::Arguments& args) {
            const auto function = args.value("-func");
            if (!function) {
                std::cerr << "Error: postProcess: -func <name> is required: the function "
                             "object of system/sphDict's functions to run\n";
                return 1;
            }
            const auto sph = io::readSphDict(args.caseDir / "system" / "sphDict");
            const auto times =
                core::selectTimes(core::timeDirectories(args.caseDir),
                                  args.value("-time").value_or(""), args.has("-latestTime"));
            if (times.empty()) {
                std::cerr << "Error: postProcess: no time directory of " << args.caseDir.string()
                          << " is selected" << (args.has("-time") ? " by -time" : "")
                          << " (a time directory holds particles.vtp)\n";
                return 1;
            }
            const auto create =
                sph.solver == "iisph" ? iisph::createIisphSolver : wcsph::createWcsphSolver;
            for (std::size_t i = 0; i < times.size(); ++i) {
                std::cout << "Time = " << times[i].name << "\n";
                solvers::SetupMode mode;
                mode.checkOnly = true;
                mode.startFile = core::particleFile(times[i].path);
                mode.postProcess = solvers::PostProcessing{*function, times.front().value, i > 0};
                std::ostringstream setupLog; // the solver's banner, once per time: not shown
                create(args.caseDir, sph, setupLog, mode);
            }
            std::cout << "\nWrote " << times.size() << " row" << (times.size() == 1 ? "" : "s")
                      << " of " << *function << " to postProcessing/" << *function << "/"
                      << core::timeName(times.front().value) << "/\nEnd\n";
            return 0;
        },
        {{"-func", "<name>", "the function object (a name under functions: of system/sphDict)"},
         {"-time", "<ranges>", "the times: 0.1,0.2:0.5,:0.3,0.4: (bounds included; default all)"},
         {"-latestTime", "", "the newest selected time only"}});
}
