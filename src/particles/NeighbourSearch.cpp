#include "NeighbourSearch.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sluice::particles {

template <int Dim>
NeighbourSearch<Dim>::NeighbourSearch(double radius, std::optional<PeriodicDomain<Dim>> domain)
    : radius_(radius)
    , radius2_(radius * radius) {
    if (!(radius > 0.0) || !std::isfinite(radius)) {
        throw std::invalid_argument("NeighbourSearch: the radius must be positive");
    }
    if (domain) {
        for (int k = 0; k < Dim; ++k) {
            periodic_[k] = domain->periodic[k];
            if (!periodic_[k]) {
                continue;
            }
            const double length = domain->max[k] - domain->min[k];
            if (!(length >= 3.0 * radius)) {
                throw std::invalid_argument(
                    "a periodic direction needs a period of at least 3 kernel support radii (" +
                    std::to_string(3.0 * radius) + " m), found " + std::to_string(length) + " m");
            }
            period_[k] = length;
            invPeriod_[k] = 1.0 / length;
            origin_[k] = domain->min[k];
            cells_[k] = static_cast<long>(std::floor(length / radius));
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
            cellSize_[k] = radius_;
            invCellSize_[k] = 1.0 / radius_;
            origin_[k] = lo[k];
            const double extent = (hi[k] - lo[k]) * invCellSize_[k];
            if (extent > 1e8) {
                throw std::runtime_error("NeighbourSearch: particles spread over more than 1e8 cells");
            }
            cells_[k] = static_cast<long>(extent) + 1;
        }
        total *= cells_[k];
    }
    if (total > 64 * std::max<long>(n, 1024)) {
        throw std::runtime_error("NeighbourSearch: the particles' bounding box needs " +
                                 std::to_string(total) + " cells for " + std::to_string(n) +
                                 " particles; a particle has probably left the domain");
    }

    cellOfParticle_.resize(positions.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        cellOfParticle_[i] = linearCell(cellCoordinates(positions[i]));
    }

    // Counting sort by cell: stable, so equal cells keep index order.
    cellStart_.assign(static_cast<std::size_t>(total) + 1, 0);
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        ++cellStart_[cellOfParticle_[i] + 1];
    }
    for (long c = 0; c < total; ++c) {
        cellStart_[c + 1] += cellStart_[c];
    }
    sortedIndex_.resize(positions.size());
    // cellStart_[c] is used as the insertion cursor of cell c, then restored.
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        sortedIndex_[cellStart_[cellOfParticle_[i]]++] = static_cast<std::size_t>(i);
    }
    for (long c = total; c > 0; --c) {
        cellStart_[c] = cellStart_[c - 1];
    }
    cellStart_[0] = 0;
}

template <int Dim>
void NeighbourSearch<Dim>::findNeighbours(const std::vector<Vec>& positions) {
    build(positions);
    const std::size_t n = positions.size();
    offsets_.resize(n + 1);
    const int threads = omp_get_max_threads();
    threadBuffers_.resize(static_cast<std::size_t>(threads));
    threadFirst_.assign(static_cast<std::size_t>(threads) + 1, 0);

    // Each thread takes one contiguous block of particles into its own buffer; the blocks are
    // then copied behind each other into the flat array.
#pragma omp parallel num_threads(threads)
    {
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        const auto nt = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t first = n * t / nt;
        const std::size_t last = n * (t + 1) / nt;
        auto& buffer = threadBuffers_[t];
        buffer.clear();
        for (std::size_t i = first; i < last; ++i) {
            offsets_[i] = buffer.size();
            forEachNeighbourOf(positions[i], positions, [&](std::size_t j) {
                if (j != i) {
                    buffer.push_back(static_cast<Index>(j));
                }
            });
        }
        threadFirst_[t + 1] = buffer.size();
#pragma omp barrier
#pragma omp single
        {
            for (std::size_t k = 0; k < nt; ++k) {
                threadFirst_[k + 1] += threadFirst_[k];
            }
            neighbourIndex_.resize(threadFirst_[nt]);
            offsets_[n] = threadFirst_[nt];
        }
        for (std::size_t i = first; i < last; ++i) {
            offsets_[i] += threadFirst_[t];
        }
        std::copy(buffer.begin(), buffer.end(),
                  neighbourIndex_.begin() + static_cast<std::ptrdiff_t>(threadFirst_[t]));
    }
}

template <int Dim>
std::size_t NeighbourSearch<Dim>::memoryBytes() const {
    std::size_t bytes = cellOfParticle_.capacity() * sizeof(long) +
                        cellStart_.capacity() * sizeof(std::size_t) +
                        sortedIndex_.capacity() * sizeof(std::size_t) +
                        offsets_.capacity() * sizeof(std::size_t) +
                        neighbourIndex_.capacity() * sizeof(Index);
    for (const auto& b : threadBuffers_) {
        bytes += b.capacity() * sizeof(Index);
    }
    return bytes;
}

template class NeighbourSearch<2>;
template class NeighbourSearch<3>;

} // namespace sluice::particles
