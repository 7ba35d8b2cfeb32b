// SPDX-License-Identifier: Apache-2.0
#include "NeighbourSearch.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace sluice::particles {

template <int Dim>
NeighbourSearch<Dim>::NeighbourSearch(double radius, std::optional<PeriodicDomain<Dim>> domain,
                                      double skin)
    : radius_(radius + skin)
    , radius2_((radius + skin) * (radius + skin))
    , skin_(skin) {
    if (!(radius > 0.0) || !std::isfinite(radius)) {
        throw std::invalid_argument("NeighbourSearch: the radius must be positive");
    }
    if (!(skin >= 0.0) || !std::isfinite(skin)) {
        throw std::invalid_argument("NeighbourSearch: the skin must not be negative");
    }
    if (domain) {
        for (int k = 0; k < Dim; ++k) {
            periodic_[k] = domain->periodic[k];
            if (!periodic_[k]) {
                continue;
            }
            anyPeriodic_ = true;
            const double length = domain->max[k] - domain->min[k];
            if (!(length >= 3.0 * radius_)) {
                throw std::invalid_argument(
                    "a periodic direction needs a period of at least 3 kernel support radii (" +
                    std::to_string(3.0 * radius_) + " m with the skin), found " +
                    std::to_string(length) + " m");
            }
            period_[k] = length;
            invPeriod_[k] = 1.0 / length;
            origin_[k] = domain->min[k];
            cells_[k] = static_cast<long>(std::floor(length * cellsPerRadius / radius_));
            cellSize_[k] = length / static_cast<double>(cells_[k]);
            invCellSize_[k] = 1.0 / cellSize_[k];
        }
    }
}

template <int Dim>
std::array<long, Dim> NeighbourSearch<Dim>::cellCoordinates(const Vec& x) const {
    std::array<long, Dim> c{};
    for (int k = 0; k < Dim; ++k) {
        c[k] = static_cast<long>(std::floor((x[k] - origin_[k]) * invCellSize_[k]));
        if (periodic_[k]) {
            c[k] %= cells_[k];
            if (c[k] < 0) {
                c[k] += cells_[k];
            }
        }
    }
    return c;
}

template <int Dim>
long NeighbourSearch<Dim>::linearCell(const std::array<long, Dim>& cell) const {
    long lin = 0;
    for (int k = Dim - 1; k >= 0; --k) {
        long c = cell[k];
        if (periodic_[k]) {
            c = (c + cells_[k]) % cells_[k];
        } else if (c < 0 || c >= cells_[k]) {
            return -1;
        }
        lin = lin * cells_[k] + c;
    }
    return lin;
}

template <int Dim>
void NeighbourSearch<Dim>::build(const std::vector<Vec>& positions) {
    const auto n = static_cast<std::ptrdiff_t>(positions.size());
    if (positions.size() > std::numeric_limits<Index>::max()) {
        throw std::length_error("NeighbourSearch: too many particles for 32-bit indices");
    }

    // The grid spans the particles' bounding box along non-periodic directions.
    Vec lo = Vec::Constant(std::numeric_limits<double>::max());
    Vec hi = Vec::Constant(std::numeric_limits<double>::lowest());
    for (const auto& x : positions) {
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
    }
    long total = 1;
    for (int k = 0; k < Dim; ++k) {
        if (!periodic_[k]) {
            if (n == 0 || !std::isfinite(lo[k]) || !std::isfinite(hi[k])) {
                lo[k] = hi[k] = 0.0;
            }
            cellSize_[k] = radius_ / cellsPerRadius;
            invCellSize_[k] = cellsPerRadius / radius_;
            origin_[k] = lo[k];
            const double extent = (hi[k] - lo[k]) * invCellSize_[k];
            if (extent > 1e8) {
                throw std::runtime_error(
                    "NeighbourSearch: particles spread over more than 1e8 cells");
            }
            cells_[k] = static_cast<long>(extent) + 1;
        }
        total *= cells_[k];
    }
    if (total > 512 * std::max<long>(n, 1024) ||
        total >= static_cast<long>(std::numeric_limits<Index>::max())) {
        throw std::runtime_error("NeighbourSearch: the particles' bounding box needs " +
                                 std::to_string(total) + " cells for " + std::to_string(n) +
                                 " particles; a particle has probably left the domain");
    }

    cellOfParticle_.resize(positions.size());
    // Only a position that is not finite falls outside the grid spanned above; the counting
    // sort below would write out of bounds for it, so the first such particle is an error.
    std::ptrdiff_t firstOutside = n;
#pragma omp parallel for schedule(static) reduction(min : firstOutside)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const long cell = positions[i].allFinite() ? linearCell(cellCoordinates(positions[i])) : -1;
        cellOfParticle_[i] = static_cast<Index>(std::max<long>(cell, 0));
        if (cell < 0) {
            firstOutside = std::min(firstOutside, i);
        }
    }
    if (firstOutside < n) {
        std::string at;
        for (int k = 0; k < Dim; ++k) {
            at += (k ? ", " : "") + std::to_string(positions[firstOutside][k]);
        }
        throw std::runtime_error("NeighbourSearch: particle " + std::to_string(firstOutside) +
                                 " at (" + at +
                                 ") m is outside the search grid: its position is not finite");
    }

    // Counting sort by cell: stable, so equal cells keep index order.
    cellStart_.assign(static_cast<std::size_t>(total) + 1, Index{0});
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        ++cellStart_[cellOfParticle_[i] + 1];
    }
    for (long c = 0; c < total; ++c) {
        cellStart_[c + 1] += cellStart_[c];
    }
    sortedIndex_.resize(positions.size());
    // cellStart_[c] is used as the insertion cursor of cell c, then restored.
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        sortedIndex_[cellStart_[cellOfParticle_[i]]++] = static_cast<Index>(i);
    }
    for (long c = total; c > 0; --c) {
        cellStart_[c] = cellStart_[c - 1];
    }
    cellStart_[0] = 0;

    // Particles already in cell order need no sorted copy of their positions.
    bool identity = true;
#pragma omp parallel for schedule(static) reduction(&& : identity)
    for (std::ptrdiff_t s = 0; s < n; ++s) {
        identity = identity && sortedIndex_[s] == static_cast<Index>(s);
    }
    inCellOrder_ = identity;
}

template <int Dim>
std::size_t NeighbourSearch<Dim>::collectNeighbours(std::size_t i, const Vec& xi, const Vec* sorted,
                                                    Sink& sink, std::size_t count,
                                                    bool onlyActive) const {
    const auto c = cellCoordinates(xi);
    // Rows of cells along x are contiguous in the cell order, so the three cells of a stencil
    // row are one range of sorted particles (three ranges where x wraps around). Every
    // candidate is written and the count advances only for a neighbour: no branch to mispredict
    // in the innermost loop, where most candidates are rejected. The loop is instantiated for
    // each combination of periodic and kinds, so that it holds no test but the distance; its
    // operands are copied to locals, since a store through `out` could otherwise alias them.
    std::array<double, Dim> centre{};
    for (int k = 0; k < Dim; ++k) {
        centre[k] = xi[k];
    }
    const auto scan = [&](auto periodicTag, auto onlyActiveTag, auto storeTag, std::size_t first,
                          std::size_t last) {
        constexpr bool periodic = decltype(periodicTag)::value;
        constexpr bool activeOnly = decltype(onlyActiveTag)::value;
        constexpr bool store = decltype(storeTag)::value;
        Index* const out = sink.out;
        const Index* const index = sortedIndex_.data();
        const double* const x = sorted->data();
        const std::uint8_t* const active = inCellOrder_ ? active_.data() : sortedActive_.data();
        const double r2 = radius2_;
        const std::array<double, Dim> c0 = centre;
        std::array<double, Dim> period{};
        std::array<double, Dim> invPeriod{};
        for (int k = 0; k < Dim; ++k) {
            period[k] = periodic_[k] ? period_[k] : 0.0;
            invPeriod[k] = periodic_[k] ? invPeriod_[k] : 0.0;
        }
        std::size_t k = count;
        for (std::size_t s = first; s < last; ++s) {
            const std::size_t j = index[s];
            if constexpr (store) {
                out[k] = static_cast<Index>(j);
            }
            double d2 = 0.0;
            for (int a = 0; a < Dim; ++a) {
                double d = c0[a] - x[Dim * s + a];
                if constexpr (periodic) {
                    d = minimumImage(d, period[a], invPeriod[a]);
                }
                d2 += d * d;
            }
            bool take = (d2 < r2) & (j != i);
            if constexpr (activeOnly) {
                take = take & (active[s] != 0);
            }
            k += static_cast<std::size_t>(take);
        }
        count = k;
    };
    const auto scanRange = [&](std::size_t first, std::size_t last) {
        using yes = std::true_type;
        using no = std::false_type;
        const auto withStore = [&](auto periodicTag, auto onlyActiveTag) {
            // Every candidate is written: the sink needs room for all of them, else it only
            // counts from now on.
            sink.largestRange = std::max(sink.largestRange, last - first);
            sink.overflowed = sink.overflowed || count + (last - first) > sink.capacity;
            if (sink.overflowed) {
                scan(periodicTag, onlyActiveTag, no{}, first, last);
            } else {
                scan(periodicTag, onlyActiveTag, yes{}, first, last);
            }
        };
        if (anyPeriodic_) {
            onlyActive ? withStore(yes{}, yes{}) : withStore(yes{}, no{});
        } else {
            onlyActive ? withStore(no{}, yes{}) : withStore(no{}, no{});
        }
    };
    // Only the cells of the stencil that come within the radius of xi are scanned: gap2[k][d]
    // is the squared distance along direction k from xi to the cells d - w away (zero for its
    // own), from xi's place inside its cell; a cell whose gaps add up to the radius or more is
    // skipped (about a third of the 5^3 cells in 3D). The margin keeps every cell that rounding
    // could bring within the radius.
    constexpr long w = cellsPerRadius;
    const double reach2 = radius2_ * (1.0 + 1e-6);
    std::array<std::array<double, 2 * w + 1>, Dim> gap2{};
    for (int k = 0; k < Dim; ++k) {
        const double t = (xi[k] - origin_[k]) * invCellSize_[k];
        const double u = t - std::floor(t); // where xi sits in its cell, in [0, 1]
        for (long d = -w; d <= w; ++d) {
            // d - u >= 0 for d >= 1, u - d - 1 = u + |d| - 1 >= 0 for d <= -1
            const double g = d > 0 ? (static_cast<double>(d) - u)
                                   : (d < 0 ? (u - static_cast<double>(d) - 1.0) : 0.0);
            gap2[k][d + w] = g * g * cellSize_[k] * cellSize_[k];
        }
    }
    const auto scanRow = [&](std::array<long, Dim> row, double across2) {
        long lo = -w;
        while (lo < 0 && gap2[0][lo + w] + across2 >= reach2) {
            ++lo;
        }
        long hi = w;
        while (hi > 0 && gap2[0][hi + w] + across2 >= reach2) {
            --hi;
        }
        if (!periodic_[0]) {
            row[0] = std::max<long>(c[0] + lo, 0);
            const long first = linearCell(row);
            if (first < 0) {
                return;
            }
            const long span = std::min<long>(c[0] + hi, cells_[0] - 1) - row[0];
            if (span >= 0) {
                scanRange(cellStart_[first], cellStart_[first + span + 1]);
            }
            return;
        }
        for (long dx = lo; dx <= hi; ++dx) {
            row[0] = c[0] + dx;
            const long cell = linearCell(row);
            if (cell >= 0) {
                scanRange(cellStart_[cell], cellStart_[cell + 1]);
            }
        }
    };
    std::array<long, Dim> row = c;
    if constexpr (Dim == 2) {
        for (long dy = -w; dy <= w; ++dy) {
            if (gap2[1][dy + w] < reach2) {
                row[1] = c[1] + dy;
                scanRow(row, gap2[1][dy + w]);
            }
        }
    } else {
        for (long dz = -w; dz <= w; ++dz) {
            for (long dy = -w; dy <= w; ++dy) {
                const double across2 = gap2[1][dy + w] + gap2[2][dz + w];
                if (across2 < reach2) {
                    row[1] = c[1] + dy;
                    row[2] = c[2] + dz;
                    scanRow(row, across2);
                }
            }
        }
    }
    return count;
}

template <int Dim>
void NeighbourSearch<Dim>::findNeighbours(const std::vector<Vec>& positions) {
    build(positions);
    fillLists(positions, nullptr);
}

template <int Dim>
void NeighbourSearch<Dim>::findNeighbours(const std::vector<Vec>& positions,
                                          const std::vector<std::int32_t>& kind,
                                          std::size_t listed) {
    build(positions);
    listNeighbours(positions, kind, listed);
}

template <int Dim>
void NeighbourSearch<Dim>::adoptCellOrder() {
    // Particle i is now the old sortedIndex_[i]: cell ranges stay as they are, and the
    // particles of cell c are cellStart_[c] .. cellStart_[c + 1] - 1.
    const auto n = static_cast<std::ptrdiff_t>(sortedIndex_.size());
    const auto cells = static_cast<long>(cellCount());
#pragma omp parallel for schedule(static)
    for (long c = 0; c < cells; ++c) {
        for (std::size_t s = cellStart_[c]; s < cellStart_[c + 1]; ++s) {
            cellOfParticle_[s] = static_cast<Index>(c);
        }
    }
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t s = 0; s < n; ++s) {
        sortedIndex_[s] = static_cast<Index>(s);
    }
    inCellOrder_ = true;
    sortedPosition_ = {}; // the particles' own positions serve from now on
}

template <int Dim>
void NeighbourSearch<Dim>::listNeighbours(const std::vector<Vec>& positions,
                                          const std::vector<std::int32_t>& kind,
                                          std::size_t listed) {
    const auto n = static_cast<std::ptrdiff_t>(positions.size());
    active_.resize(positions.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        active_[i] = kind[i] == 0 ? 1 : 0;
    }
    if (inCellOrder_) {
        sortedActive_ = {};
    } else {
        sortedActive_.resize(positions.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t s = 0; s < n; ++s) {
            sortedActive_[s] = active_[sortedIndex_[s]];
        }
    }
    cellActive_.assign(cellStart_.size() - 1, 0);
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (active_[i] != 0) {
            cellActive_[cellOfParticle_[i]] = 1;
        }
    }
    markCellsNearActive();
    fillLists(positions, &kind, listed);
}

template <int Dim>
bool NeighbourSearch<Dim>::listsHold(const std::vector<Vec>& positions) const {
    if (!(skin_ > 0.0) || listedCount_ == 0 || listedCount_ != positions.size()) {
        return false;
    }
    const auto m = static_cast<std::ptrdiff_t>(moving_.size());
    double largest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest)
    for (std::ptrdiff_t k = 0; k < m; ++k) {
        const Vec listed = listedOrigin_ + listed_[k].template cast<double>();
        largest = std::max(largest, separation(positions[moving_[k]], listed).squaredNorm());
    }
    // The listed positions are single precision: a particle has moved at most the distance
    // measured plus their largest rounding error.
    const double allowed = 0.5 * skin_ - listedError_;
    return allowed > 0.0 && largest <= allowed * allowed;
}

template <int Dim>
void NeighbourSearch<Dim>::markCellsNearActive() {
    // cellActive_ dilated by the stencil, one direction at a time: a cell is near a kind-0
    // particle when one is within cellsPerRadius cells of it along every direction.
    const long total = static_cast<long>(cellActive_.size());
    // Each pass reads cellActive_ and writes nearActive_; from the second pass on, cellActive_
    // holds the last pass's result (it is not needed after them).
    nearActive_.resize(cellActive_.size());
    long stride = 1; // of direction k in the linear cell index
    for (int k = 0; k < Dim; ++k) {
        const long cells = cells_[k];
        const long outer = total / (stride * cells);
        if (k > 0) {
            cellActive_.swap(nearActive_);
        }
        const std::uint8_t* const from = cellActive_.data();
#pragma omp parallel for collapse(2) schedule(static)
        for (long o = 0; o < outer; ++o) {
            for (long c = 0; c < cells; ++c) {
                const long base = (o * cells + c) * stride;
                for (long in = 0; in < stride; ++in) {
                    std::uint8_t near = 0;
                    for (long d = -cellsPerRadius; d <= cellsPerRadius; ++d) {
                        long other = c + d;
                        if (periodic_[k]) {
                            other = (other + cells) % cells;
                        } else if (other < 0 || other >= cells) {
                            continue;
                        }
                        near |= from[base + (other - c) * stride + in];
                    }
                    nearActive_[base + in] = near;
                }
            }
        }
        stride *= cells;
    }
}

template <int Dim>
void NeighbourSearch<Dim>::fillLists(const std::vector<Vec>& positions,
                                     const std::vector<std::int32_t>* kind, std::size_t listed) {
    const std::size_t n = positions.size();
    const auto m = static_cast<std::ptrdiff_t>(n);
    // Candidates are read in cell order: the positions themselves once they are in it, else a
    // sorted copy of them.
    if (!inCellOrder_) {
        sortedPosition_.resize(n);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t s = 0; s < m; ++s) {
            sortedPosition_[s] = positions[sortedIndex_[s]];
        }
    }
    start_.resize(n);
    const auto threads = static_cast<std::size_t>(omp_get_max_threads());
    threadBuffers_.resize(std::max(threadBuffers_.size(), threads));
    blocks_.assign(threads, Block{});
    entries_ = 0;

    // Each thread fills its own buffer for one contiguous block of particles (by index: in cell
    // order once they are in it); start_ says where each list starts in it. A buffer too small
    // for the block (always, the first time) is not grown while it is filled: the block's
    // entries are counted to its end, then the buffer is given back and made anew of that size
    // and 5 % more, and the block listed again, so that no two buffers of a thread live at once.
    const Vec* const sorted = inCellOrder_ ? positions.data() : sortedPosition_.data();
    std::size_t entries = 0;
    bool tooMany = false;
#pragma omp parallel reduction(+ : entries) reduction(|| : tooMany)
    {
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        const auto nt = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t first = n * t / nt;
        const std::size_t last = n * (t + 1) / nt;
        auto& buffer = threadBuffers_[t];
        const auto listBlock = [&](Sink& sink) {
            std::size_t count = 0;
            for (std::size_t i = first; i < last; ++i) {
                start_[i] = static_cast<Index>(count);
                const bool passive = kind != nullptr && active_[i] == 0;
                if (i < listed && (!passive || nearActive_[cellOfParticle_[i]] != 0)) {
                    count = collectNeighbours(i, positions[i], sorted, sink, count, passive);
                }
            }
            return count;
        };
        Sink sink{buffer.data(), buffer.size()};
        std::size_t count = listBlock(sink);
        while (sink.overflowed) {
            buffer = {};
            buffer.resize(count + count / 20 + sink.largestRange + 1024);
            sink = Sink{buffer.data(), buffer.size()};
            count = listBlock(sink);
        }
        tooMany = count > std::numeric_limits<Index>::max();
        blocks_[t] = {first, last, buffer.data(), count};
        entries += count;
    }
    if (tooMany) {
        throw std::length_error(
            "NeighbourSearch: more than 2^32 neighbour entries in one thread's block");
    }
    entries_ = entries;
    for (std::size_t t = 1; t < blocks_.size(); ++t) {
        blocks_[t].base = blocks_[t - 1].base + blocks_[t - 1].count;
    }
    ++listings_;
    static std::atomic<std::uint64_t> lastListingId{0};
    listingId_ = ++lastListingId;
    listedCount_ = n;
    if (skin_ > 0.0) {
        // Where the particles that can move are (all, or all but the fixed walls), in single
        // precision from the grid's centre, with the largest rounding error that makes.
        const auto movable = [&](std::size_t i) {
            return kind == nullptr || (*kind)[i] != static_cast<std::int32_t>(Kind::wall);
        };
        std::size_t movers = 0;
        for (std::size_t i = 0; i < n; ++i) {
            movers += movable(i) ? 1 : 0;
        }
        moving_.resize(movers);
        movers = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (movable(i)) {
                moving_[movers++] = static_cast<Index>(i);
            }
        }
        for (int k = 0; k < Dim; ++k) {
            listedOrigin_[k] = origin_[k] + 0.5 * static_cast<double>(cells_[k]) * cellSize_[k];
        }
        listed_.resize(movers);
        const auto count = static_cast<std::ptrdiff_t>(movers);
        double error = 0.0;
#pragma omp parallel for schedule(static) reduction(max : error)
        for (std::ptrdiff_t k = 0; k < count; ++k) {
            const Vec offset = positions[moving_[k]] - listedOrigin_;
            listed_[k] = offset.template cast<float>();
            error = std::max(error, (listed_[k].template cast<double>() - offset).norm());
        }
        listedError_ = error;
    }
}

template <int Dim>
std::size_t NeighbourSearch<Dim>::memoryBytes() const {
    std::size_t bytes =
        cellOfParticle_.capacity() * sizeof(Index) + cellStart_.capacity() * sizeof(Index) +
        sortedIndex_.capacity() * sizeof(Index) + sortedPosition_.capacity() * sizeof(Vec) +
        start_.capacity() * sizeof(Index) + blocks_.capacity() * sizeof(Block) +
        listed_.capacity() * sizeof(listed_[0]) + sortedActive_.capacity() +
        cellActive_.capacity() + nearActive_.capacity() + active_.capacity() +
        moving_.capacity() * sizeof(Index);
    for (const auto& b : threadBuffers_) {
        bytes += b.capacity() * sizeof(Index);
    }
    return bytes;
}

template class NeighbourSearch<2>;
template class NeighbourSearch<3>;

} // namespace sluice::particles
