// SPDX-License-Identifier: Apache-2.0
#include "Clock.hpp"

#include <chrono>
#include <ctime>

namespace sluice::core {

namespace {
const auto processStart = std::chrono::steady_clock::now();
} // namespace

double cpuSeconds() {
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

double clockSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - processStart).count();
}

} // namespace sluice::core
