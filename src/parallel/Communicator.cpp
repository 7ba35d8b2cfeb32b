// SPDX-License-Identifier: Apache-2.0
#include "Communicator.hpp"

#include <limits>
#include <stdexcept>
#include <vector>

namespace sluice::parallel {

MpiSession::MpiSession(int& argc, char**& argv) {
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    if (provided < MPI_THREAD_FUNNELED) {
        MPI_Abort(MPI_COMM_WORLD, 1);
    }
}

MpiSession::~MpiSession() {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized) {
        MPI_Finalize();
    }
}

Communicator::Communicator()
    : comm_(MPI_COMM_WORLD) {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
        throw std::logic_error("parallel::Communicator: MPI is not started (MpiSession)");
    }
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
}

double Communicator::max(double x) const {
    double y = x;
    MPI_Allreduce(&x, &y, 1, MPI_DOUBLE, MPI_MAX, comm_);
    return y;
}

double Communicator::min(double x) const {
    double y = x;
    MPI_Allreduce(&x, &y, 1, MPI_DOUBLE, MPI_MIN, comm_);
    return y;
}

double sumInRankOrder(MPI_Comm comm, double x) {
    int size = 1;
    MPI_Comm_size(comm, &size);
    std::vector<double> all(static_cast<std::size_t>(size));
    MPI_Allgather(&x, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, comm);
    double s = 0.0;
    for (const double v : all) {
        s += v;
    }
    return s;
}

double Communicator::sum(double x) const {
    return sumInRankOrder(comm_, x);
}

std::int64_t Communicator::sum(std::int64_t x) const {
    std::int64_t y = x;
    MPI_Allreduce(&x, &y, 1, MPI_INT64_T, MPI_SUM, comm_);
    return y;
}

bool Communicator::any(bool x) const {
    int in = x ? 1 : 0;
    int out = in;
    MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MAX, comm_);
    return out != 0;
}

std::optional<std::string> Communicator::first(const std::optional<std::string>& text) const {
    const int mine = text ? rank_ : size_;
    int lowest = mine;
    MPI_Allreduce(&mine, &lowest, 1, MPI_INT, MPI_MIN, comm_);
    if (lowest == size_) {
        return std::nullopt;
    }
    long length = lowest == rank_ ? static_cast<long>(text->size()) : 0;
    MPI_Bcast(&length, 1, MPI_LONG, lowest, comm_);
    std::string s = lowest == rank_ ? *text : std::string(static_cast<std::size_t>(length), ' ');
    MPI_Bcast(s.data(), static_cast<int>(length), MPI_CHAR, lowest, comm_);
    return s;
}

void Communicator::barrier() const {
    MPI_Barrier(comm_);
}

std::vector<std::byte> Communicator::gatherOnMaster(const std::vector<std::byte>& mine) const {
    // Decided on every rank alike, so that all throw or none.
    if (sum(static_cast<std::int64_t>(mine.size())) > std::numeric_limits<int>::max()) {
        throw std::length_error("gathering the particles on rank 0 for the function objects: "
                                "over 2 GB; run them afterwards with postProcess");
    }
    const int count = static_cast<int>(mine.size());
    std::vector<int> counts(isMaster() ? static_cast<std::size_t>(size_) : 0);
    MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_);
    std::vector<int> offsets(counts.size(), 0);
    std::size_t total = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
        offsets[r] = static_cast<int>(total);
        total += static_cast<std::size_t>(counts[r]);
    }
    std::vector<std::byte> all(total);
    MPI_Gatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE,
                0, comm_);
    return all;
}

} // namespace sluice::parallel
