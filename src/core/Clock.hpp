// SPDX-License-Identifier: Apache-2.0
#pragma once
// The two times an OpenFOAM log reports: ExecutionTime, the CPU time the process has used over
// all its threads, and ClockTime, the wall-clock time since it started.

namespace sluice::core {

/// CPU seconds this process has used, every thread's summed [s].
double cpuSeconds();
/// Wall-clock seconds since the process started (since the library was loaded) [s].
double clockSeconds();

} // namespace sluice::core
