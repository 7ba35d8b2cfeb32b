// SPDX-License-Identifier: Apache-2.0
#pragma once
// Test points for the parallel tests: a jittered lattice, each rank given a contiguous slice of
// it by global index (as a file read on every rank would), and the whole lattice gathered.

#include "parallel/Communicator.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <vector>

namespace sluice::parallel::test {

template <int Dim>
struct Points {
    std::vector<Eigen::Matrix<double, Dim, 1>> position;
    std::vector<std::int64_t> id;
};

/// The lattice point of global index g: `side` points per direction, spacing 1, jittered by up
/// to `jitter` by a hash of g (0: an exact lattice, whose rows lie on the cuts).
template <int Dim>
Eigen::Matrix<double, Dim, 1> latticePoint(std::int64_t g, long side, double jitter = 0.3) {
    Eigen::Matrix<double, Dim, 1> x;
    std::int64_t rest = g;
    for (int d = 0; d < Dim; ++d) {
        const auto hash = static_cast<std::uint64_t>(g * 2654435761LL + d * 40503LL) % 1000;
        x[d] =
            static_cast<double>(rest % side) + jitter * (static_cast<double>(hash) / 500.0 - 1.0);
        rest /= side;
    }
    return x;
}

template <int Dim>
long pointCount(long side) {
    return Dim == 2 ? side * side : side * side * side;
}

/// This rank's slice of the lattice.
template <int Dim>
Points<Dim> slice(const Communicator& comm, long side, double jitter = 0.3) {
    const long n = pointCount<Dim>(side);
    const long first = n * comm.rank() / comm.size(), last = n * (comm.rank() + 1) / comm.size();
    Points<Dim> p;
    for (long g = first; g < last; ++g) {
        p.position.push_back(latticePoint<Dim>(g, side, jitter));
        p.id.push_back(g);
    }
    return p;
}

template <int Dim>
Points<Dim> whole(long side, double jitter = 0.3) {
    Points<Dim> p;
    for (long g = 0; g < pointCount<Dim>(side); ++g) {
        p.position.push_back(latticePoint<Dim>(g, side, jitter));
        p.id.push_back(g);
    }
    return p;
}

/// Every rank's ids, gathered on every rank.
inline std::vector<std::int64_t> gatherIds(const Communicator& comm,
                                           const std::vector<std::int64_t>& mine) {
    const int n = static_cast<int>(mine.size());
    std::vector<int> counts(static_cast<std::size_t>(comm.size())), offsets(counts.size(), 0);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm.handle());
    for (std::size_t r = 1; r < counts.size(); ++r) {
        offsets[r] = offsets[r - 1] + counts[r - 1];
    }
    std::vector<std::int64_t> all(static_cast<std::size_t>(offsets.back() + counts.back()));
    MPI_Allgatherv(mine.data(), n, MPI_INT64_T, all.data(), counts.data(), offsets.data(),
                   MPI_INT64_T, comm.handle());
    return all;
}

} // namespace sluice::parallel::test
