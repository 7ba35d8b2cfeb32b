// SPDX-License-Identifier: Apache-2.0
#pragma once
// The shell every Sluice application shares: the -case option, a banner, and the exit codes of
// the case format (1 for bad input, before anything is written).

#include <filesystem>
#include <functional>
#include <string>

namespace sluice::core {

struct Arguments {
    std::filesystem::path caseDir = "."; ///< -case <dir>, default the working directory
};

/// Parses the arguments, prints the banner, runs `body` (whose result is the exit status) and
/// turns exceptions into messages: InputError and any other exception -> "Error: ..." on
/// stderr, exit status 1.
int runApplication(const std::string& name, const std::string& purpose, int argc, char** argv,
                   const std::function<int(const Arguments&)>& body);

} // namespace sluice::core
