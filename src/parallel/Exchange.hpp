// SPDX-License-Identifier: Apache-2.0
#pragma once
// Exchange: sending records of particles to other ranks. An ExchangePlan is Zoltan's
// communication plan (Zoltan_Comm_Create) for a list of destinations, one per record sent; its
// exchange() sends the records and receives the others' (in the order of the sending ranks,
// each rank's records in the order it listed them, so a run is reproducible). A record is one
// element of each of a particle's fields (numbers or fixed-size Eigen vectors), packed by
// pack() and unpacked by unpack() in the order the fields are named.

#include "parallel/Communicator.hpp"

#include <cstddef>
#include <cstring>
#include <type_traits>
#include <vector>

struct Zoltan_Comm_Obj;

namespace sluice::parallel {

class ExchangePlan {
public:
    /// Collective: every rank builds its plan at the same time.
    ExchangePlan(const Communicator& comm, const std::vector<int>& destinations);
    ~ExchangePlan();
    ExchangePlan(const ExchangePlan&) = delete;
    ExchangePlan& operator=(const ExchangePlan&) = delete;

    std::size_t sendCount() const { return sendCount_; }
    std::size_t receiveCount() const { return receiveCount_; }
    /// Collective: `send` holds sendCount() records of `recordBytes` each, in the order of the
    /// destinations; `received` gets receiveCount() records.
    void exchange(const std::vector<std::byte>& send, std::size_t recordBytes,
                  std::vector<std::byte>& received) const;

private:
    Zoltan_Comm_Obj* plan_ = nullptr;
    std::size_t sendCount_ = 0;
    std::size_t receiveCount_ = 0;
};

/// The bytes of one element of a field: a number, or a fixed-size Eigen vector without padding.
template <class T>
constexpr std::size_t elementBytes() {
    if constexpr (std::is_arithmetic_v<T>) {
        return sizeof(T);
    } else {
        static_assert(T::SizeAtCompileTime > 0 &&
                          sizeof(T) == sizeof(typename T::Scalar) * T::SizeAtCompileTime,
                      "a field of numbers or of fixed-size Eigen vectors");
        return sizeof(T);
    }
}

template <class... T>
constexpr std::size_t recordBytes() {
    return (elementBytes<T>() + ... + 0);
}

/// Appends, for each of `items`, the elements of `fields` at that index.
template <class Index, class... T>
void pack(const std::vector<Index>& items, std::vector<std::byte>& out,
          const std::vector<T>&... fields) {
    constexpr std::size_t bytes = recordBytes<T...>();
    const std::size_t start = out.size();
    out.resize(start + items.size() * bytes);
    const auto n = static_cast<std::ptrdiff_t>(items.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        std::byte* p = out.data() + start + static_cast<std::size_t>(k) * bytes;
        const auto i = static_cast<std::size_t>(items[static_cast<std::size_t>(k)]);
        ((std::memcpy(p, &fields[i], elementBytes<T>()), p += elementBytes<T>()), ...);
    }
}

/// Writes record k of `in` into element first + k of each of `fields` (which must be that long).
template <class... T>
void unpack(const std::vector<std::byte>& in, std::size_t first, std::vector<T>&... fields) {
    constexpr std::size_t bytes = recordBytes<T...>();
    const auto n = static_cast<std::ptrdiff_t>(in.size() / bytes);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const std::byte* p = in.data() + static_cast<std::size_t>(k) * bytes;
        const std::size_t i = first + static_cast<std::size_t>(k);
        ((std::memcpy(static_cast<void*>(&fields[i]), p, elementBytes<T>()),
          p += elementBytes<T>()),
         ...);
    }
}

/// Sends the elements `items` of `fields` to `destinations` (one per item) and writes what this
/// rank receives into the fields from element `first` on, resizing them to first + received.
template <class Index, class... T>
std::size_t sendRecords(const ExchangePlan& plan, const std::vector<Index>& items,
                        std::size_t first, std::vector<T>&... fields) {
    std::vector<std::byte> out, in;
    pack(items, out, fields...);
    plan.exchange(out, recordBytes<T...>(), in);
    (fields.resize(first + plan.receiveCount()), ...);
    unpack(in, first, fields...);
    return plan.receiveCount();
}

} // namespace sluice::parallel
