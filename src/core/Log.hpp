#pragma once
// Minimal logging: information to stdout, warnings and errors to stderr, OpenFOAM-style prefixes.

#include <string>

namespace sluice::core {

void info(const std::string& message);
void warning(const std::string& message);

/// Number of warnings printed so far (for the end-of-run summary).
int warningCount();

} // namespace sluice::core
