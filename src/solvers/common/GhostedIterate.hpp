// SPDX-License-Identifier: Apache-2.0
#pragma once
// A Krylov solve of a parallel run has the owned particles for its rows, but its operator reads
// neighbours that are ghosts: each product first sets the iterate beside the ghosts' entries,
// taken from their owners (ImplicitViscosity.cpp, iisph/projectPressure.hpp).

#include <algorithm>
#include <cstddef>
#include <vector>

namespace sluice::solvers {

/// The iterate's `rows` entries copied into `buffer` (resized to the n particles, ghosts
/// included), then refresh(buffer), which gives the ghosts' entries their owners' values: what
/// an operator over all n particles reads.
template <class T, class Refresh>
const T* iterateWithGhosts(const T* iterate, std::size_t rows, std::size_t n,
                           std::vector<T>& buffer, const Refresh& refresh) {
    buffer.resize(n);
    std::copy(iterate, iterate + rows, buffer.begin());
    refresh(buffer);
    return buffer.data();
}

} // namespace sluice::solvers
