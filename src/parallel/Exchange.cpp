// SPDX-License-Identifier: Apache-2.0
#include "Exchange.hpp"

#include <zoltan_comm.h>
#include <zoltan_types.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace sluice::parallel {

namespace {
constexpr int planTag = 7301;
constexpr int dataTag = 7302;
} // namespace

ExchangePlan::ExchangePlan(const Communicator& comm, const std::vector<int>& destinations)
    : sendCount_(destinations.size()) {
    if (destinations.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        throw std::length_error("parallel::ExchangePlan: more than 2^31 records");
    }
    std::vector<int> procs = destinations; // Zoltan takes a non-const list
    int received = 0;
    if (Zoltan_Comm_Create(&plan_, static_cast<int>(procs.size()), procs.data(), comm.handle(),
                           planTag, &received) != ZOLTAN_OK) {
        throw std::runtime_error("Zoltan_Comm_Create failed");
    }
    receiveCount_ = static_cast<std::size_t>(received);
}

ExchangePlan::~ExchangePlan() {
    Zoltan_Comm_Destroy(&plan_);
}

void ExchangePlan::exchange(const std::vector<std::byte>& send, std::size_t recordBytes,
                            std::vector<std::byte>& received) const {
    if (send.size() != sendCount_ * recordBytes) {
        throw std::invalid_argument("parallel::ExchangePlan::exchange: records of the wrong size");
    }
    if (recordBytes > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        throw std::length_error("parallel::ExchangePlan: a record over 2 GB");
    }
    // Zoltan and MPI count a message's bytes in an int.
    const auto limit = static_cast<std::size_t>(std::numeric_limits<int>::max());
    if (send.size() > limit || receiveCount_ * recordBytes > limit) {
        throw std::length_error("an exchange of particles over 2 GB on one rank (" +
                                std::to_string(std::max(send.size(), receiveCount_ * recordBytes)) +
                                " bytes): run on more ranks");
    }
    received.resize(receiveCount_ * recordBytes);
    // Zoltan reads the send buffer only; its interface is not const.
    auto* out = const_cast<char*>(reinterpret_cast<const char*>(send.data()));
    if (Zoltan_Comm_Do(plan_, dataTag, out, static_cast<int>(recordBytes),
                       reinterpret_cast<char*>(received.data())) != ZOLTAN_OK) {
        throw std::runtime_error("Zoltan_Comm_Do failed");
    }
}

} // namespace sluice::parallel
