// SPDX-License-Identifier: Apache-2.0
// listTimes: the time directories of a case, one per line in increasing time, as OpenFOAM's
// foamListTimes prints them; with -rm it removes them instead (and rewrites the .pvd so that
// ParaView lists what is left). 0/ is left out unless -withZero is given, as there.
//
//   listTimes                        every time after 0
//   listTimes -time 0.5: -rm         remove the times from 0.5 on (before a run from 0.5)
//   listTimes -latestTime            the newest

#include "core/Application.hpp"
#include "core/Time.hpp"
#include "io/TimeDirectories.hpp"

#include <filesystem>
#include <iostream>

using namespace sluice;

int main(int argc, char** argv) {
    return core::runApplication(
        "listTimes",
        "Lists the time directories of the case (with -rm, removes them and rewrites the .pvd).",
        argc, argv,
        [](const core::Arguments& args) {
            auto all = core::timeDirectories(args.caseDir);
            if (!args.has("-withZero")) {
                std::erase_if(all, [](const auto& t) { return t.value == 0.0; });
            }
            const auto times =
                core::selectTimes(all, args.value("-time").value_or(""), args.has("-latestTime"));
            for (const auto& t : times) {
                if (args.has("-rm")) {
                    std::filesystem::remove_all(t.path);
                }
                std::cout << t.name << "\n";
            }
            if (args.has("-rm") && !times.empty()) {
                io::writePvd(args.caseDir);
            }
            return 0;
        },
        {{"-time", "<ranges>", "the times: 0.1,0.2:0.5,:0.3,0.4: (bounds included; default all)"},
         {"-latestTime", "", "the newest selected time only"},
         {"-withZero", "", "include 0/ (left out by default; -rm never removes it without this)"},
         {"-rm", "", "remove the selected time directories and rewrite the .pvd"}},
        false);
}
