// SPDX-License-Identifier: Apache-2.0
#pragma once
// The shell every Sluice application shares: the -case, -version and -help options plus the
// application's own, the banner, and the exit codes of the case format (1 for bad input, before
// anything is written).
//
// The banner, as OpenFOAM's, says what ran where:
//
//     Build   : Sluice 0.1.0, commit 59d5f8c1a2b3
//     Exec    : wcsphSolver -case damBreak2D
//     Date    : Dec 21 2026
//     Time    : 19:40:01
//     Host    : node12
//     PID     : 4711
//     Case    : <the case directory, absolute>
//     nProcs  : 1
//     Threads : 2 (OpenMP; OMP_NUM_THREADS sets it)

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sluice::core {

/// An option of one application, beside -case, -version and -help.
struct Option {
    std::string name;     ///< "-func"
    std::string argument; ///< "<name>"; empty for a flag
    std::string help;     ///< one line
};

struct Arguments {
    std::filesystem::path caseDir = ".";        ///< -case <dir>, default the working directory
    std::map<std::string, std::string> options; ///< given options: name -> argument ("" for a flag)

    bool has(const std::string& name) const { return options.count(name) != 0; }
    std::optional<std::string> value(const std::string& name) const;
};

/// Parses the arguments, prints the banner (unless `banner` is false: a utility whose output
/// scripts read, as foamListTimes), runs `body` (whose result is the exit status) and turns
/// exceptions into messages: InputError and any other exception -> "Error: ..." on stderr,
/// exit status 1.
int runApplication(const std::string& name, const std::string& purpose, int argc, char** argv,
                   const std::function<int(const Arguments&)>& body,
                   const std::vector<Option>& options = {}, bool banner = true);

/// The OpenMP threads a parallel region gets (1 without OpenMP).
int threadCount();

/// The banner's nProcs: the MPI ranks of a parallel run (default 1).
void setProcessCount(int n);

} // namespace sluice::core
