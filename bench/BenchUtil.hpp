// SPDX-License-Identifier: Apache-2.0
#pragma once
// What every benchmark prints beside its rates.

#include <sys/resource.h>

namespace sluice::bench {

/// Peak resident memory of this process so far [MiB].
inline double peakMemoryMiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

} // namespace sluice::bench
