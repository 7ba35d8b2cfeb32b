// SPDX-License-Identifier: Apache-2.0
#pragma once
// StageTimer: adds the wall-clock milliseconds of a scope to a counter (the solvers' per-stage
// times, printed by the benchmarks).

#include <chrono>

namespace sluice::solvers {

class StageTimer {
public:
    explicit StageTimer(double& milliseconds)
        : total_(milliseconds)
        , start_(std::chrono::steady_clock::now()) {}
    ~StageTimer() {
        total_ +=
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
                .count();
    }
    StageTimer(const StageTimer&) = delete;
    StageTimer& operator=(const StageTimer&) = delete;

private:
    double& total_;
    std::chrono::steady_clock::time_point start_;
};

} // namespace sluice::solvers
