// SPDX-License-Identifier: Apache-2.0
#pragma once
// The version of Sluice (CMake's project version, the one place it is set) and the git commit
// the build was made from, when it was built from a checkout (empty otherwise).

#include <string>

namespace sluice::core {

/// "0.1.0"
std::string version();
/// "59d5f8c1a2b3" (12 hex digits), or "" when not built from a git checkout.
std::string gitCommit();
/// "Sluice 0.1.0, commit 59d5f8c1a2b3", or "Sluice 0.1.0" without a commit.
std::string versionLine();

} // namespace sluice::core
