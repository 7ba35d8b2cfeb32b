// SPDX-License-Identifier: Apache-2.0
#include "Log.hpp"

#include <iostream>

namespace sluice::core {

void info(const std::string& message) {
    std::cout << message << '\n';
}

void warning(const std::string& message) {
    std::cerr << "Warning: " << message << '\n';
}

} // namespace sluice::core
