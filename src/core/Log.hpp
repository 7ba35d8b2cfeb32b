// SPDX-License-Identifier: Apache-2.0
#pragma once
// Minimal logging: information to stdout, warnings and errors to stderr, OpenFOAM-style prefixes.

#include <string>

namespace sluice::core {

void info(const std::string& message);
void warning(const std::string& message);

} // namespace sluice::core
