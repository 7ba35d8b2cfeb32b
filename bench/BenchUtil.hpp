// SPDX-License-Identifier: Apache-2.0
#pragma once
// What every benchmark prints beside its rates, and the check of its kernel setting.

#include <sys/resource.h>

#include <cstdio>
#include <string>

namespace sluice::bench {

/// Whether `which` (the command line's kernel setting) is one the dam-break benchmarks run:
/// both, likeForLike or default; otherwise says so on stderr, so that the caller exits 1.
inline bool knownSetting(const char* program, const std::string& which) {
    if (which == "both" || which == "likeForLike" || which == "default") {
        return true;
    }
    std::fprintf(stderr,
                 "%s: the kernel setting (third argument) is '%s'; expected both, "
                 "likeForLike or default\n",
                 program, which.c_str());
    return false;
}

/// Peak resident memory of this process so far [MiB].
inline double peakMemoryMiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

} // namespace sluice::bench
