// SPDX-License-Identifier: Apache-2.0
#pragma once
// OutputError: a result could not be written (a full disk, a file size limit, a directory that
// cannot be made). It is not a blow-up and not bad input: the run loop stops with its message,
// names the last complete time directory, and exits with status 3 (doc/case-format.md).

#include <stdexcept>
#include <string>

namespace sluice::core {

class OutputError : public std::runtime_error {
public:
    explicit OutputError(const std::string& what)
        : std::runtime_error(what) {}
};

} // namespace sluice::core
