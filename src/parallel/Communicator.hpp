// SPDX-License-Identifier: Apache-2.0
#pragma once
// Communicator: the ranks of a parallel run (MPI_COMM_WORLD) and the few collective operations
// the solvers need: reductions of a number, the agreement of every rank on a flag, and the text
// of the first rank that has something to say. MpiSession starts MPI for the life of a run
// (MPI_Init_thread with MPI_THREAD_FUNNELED: OpenMP threads compute, the master thread alone
// calls MPI) and finalises it at the end. A serial run never starts MPI.

#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sluice::parallel {

/// Collective: x of every rank of comm added in rank order, so that the sum does not depend on
/// the reduction tree MPI picks: a run on N ranks gives the same bits every time.
double sumInRankOrder(MPI_Comm comm, double x);

class MpiSession {
public:
    MpiSession(int& argc, char**& argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
};

class Communicator {
public:
    /// MPI_COMM_WORLD (MPI must be started).
    Communicator();

    MPI_Comm handle() const { return comm_; }
    int rank() const { return rank_; }
    int size() const { return size_; }
    bool isMaster() const { return rank_ == 0; }

    double max(double x) const;
    double min(double x) const;
    double sum(double x) const;
    std::int64_t sum(std::int64_t x) const;
    /// True on every rank when it is true on one.
    bool any(bool x) const;
    /// The text of the lowest rank that has one, on every rank; nothing when none has.
    std::optional<std::string> first(const std::optional<std::string>& text) const;
    void barrier() const;
    /// Collective: every rank's bytes, one after the other in rank order, on rank 0 (empty on
    /// the others).
    std::vector<std::byte> gatherOnMaster(const std::vector<std::byte>& mine) const;

private:
    MPI_Comm comm_;
    int rank_ = 0;
    int size_ = 1;
};

} // namespace sluice::parallel
