// SPDX-License-Identifier: Apache-2.0
#pragma once
// NeighbourSearch: cell-linked list and compressed neighbour lists, OpenMP-parallel, with optional
// periodic directions.
//
// build() bins the particles into cells of at least half the search radius (a counting sort,
// so cellOrder() is the permutation that puts particles in cell order), so that a stencil of
// 5^d cells holds 58 % fewer candidates in 3D than 3^d cells of the full radius; rows of
// cells along x are contiguous in cell order and are scanned as one range, trimmed to the cells
// that come within the radius of the particle (a third fewer candidates). findNeighbours() then
// stores, for every particle i, the indices j != i with |r_i - r_j| < radius (minimum image
// across periodic directions). Each thread keeps the lists of one block of particles in its own
// buffer, one after the other, and each particle holds where its list starts (4 bytes). A
// buffer too small for its block (always at the first listing) counts the block's pairs and is
// made anew of that size and 5 % more, never grown with the old one alive; a step with as many
// particles and pairs as the last allocates nothing. Particles in cell order (after
// adoptCellOrder()) are scanned in place, others through a sorted copy of their positions.
//
// Periodic directions need a period of at least 3 search radii (so that a particle meets at most
// one image of another, and the cell stencil holds distinct cells).
//
// Verlet skin (Verlet 1967): with skin s > 0 the lists hold every pair within radius + s, and
// they still hold every pair within radius until some particle has moved s / 2 from where it was
// when they were listed; listsHold() says whether that is so, so that a solver lists again only
// then. The extra pairs beyond the radius are the caller's to weigh: every kernel is 0 there.
// Particles listed with kind 1 (fixed walls) do not move, so only the others' listed positions
// are kept and watched, in single precision (their rounding error, measured when they are
// listed, is taken off the half skin: 1e-7 of the grid's size).

#include "particles/ParticleSet.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace sluice::particles {

/// x rounded to the nearest integer, ties to even: std::nearbyint(x) in the default rounding mode
/// (the same value), without its library call, which x86-64 without SSE4.1 makes for every pair
/// in a periodic direction. Adding 1.5 * 2^52 leaves no bit for a fraction, and subtracting it
/// again is exact; valid for |x| < 2^51 (a separation of up to 2^51 periods).
inline double roundToNearest(double x) {
    constexpr double shift = 6755399441055744.0; // 1.5 * 2^52
    return (x + shift) - shift;
}

/// The minimum image of a separation d along a periodic direction of period L (1/L given): d
/// less the nearest whole number of periods. With L = 0 and 1/L = 0, d itself.
inline double minimumImage(double d, double period, double inversePeriod) {
    return d - period * roundToNearest(d * inversePeriod);
}

/// The box a case lives in, and which of its directions wrap around.
template <int Dim>
struct PeriodicDomain {
    Eigen::Matrix<double, Dim, 1> min;
    Eigen::Matrix<double, Dim, 1> max;
    std::array<bool, Dim> periodic{};
};

template <int Dim>
class NeighbourSearch {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;
    using Index = std::uint32_t;
    static constexpr long cellsPerRadius = 2; ///< cell size = radius / cellsPerRadius

    /// @param radius  search radius [m]: the kernel's support radius
    /// @param domain  required when any direction is periodic
    /// @param skin    Verlet skin [m]: the lists hold the pairs within radius + skin
    explicit NeighbourSearch(double radius, std::optional<PeriodicDomain<Dim>> domain = {},
                             double skin = 0.0);

    /// Bins `positions` into cells (at most 2^32 - 1 particles and cells).
    void build(const std::vector<Vec>& positions);
    /// build(), then the neighbour lists of every particle.
    void findNeighbours(const std::vector<Vec>& positions);
    /// build(), then the neighbour lists, where only particles of kind 0 (fluid) get every
    /// neighbour: any other particle (a wall) lists only its kind-0 neighbours, and nothing
    /// at all when no kind-0 particle is near, which spares the walls far from the fluid.
    /// Only the first `listed` particles get lists (listNeighbours).
    void findNeighbours(const std::vector<Vec>& positions, const std::vector<std::int32_t>& kind,
                        std::size_t listed = std::numeric_limits<std::size_t>::max());
    /// After build(positions) and a reorder of the particles by cellOrder(): the cell list of
    /// the reordered positions without binning them again (cellOrder() becomes the identity).
    void adoptCellOrder();
    /// The neighbour lists (with kinds, as findNeighbours) of the positions the cell list holds.
    /// Only the first `listed` particles get lists (the others, a parallel run's ghosts, are
    /// found as neighbours but list none).
    void listNeighbours(const std::vector<Vec>& positions, const std::vector<std::int32_t>& kind,
                        std::size_t listed = std::numeric_limits<std::size_t>::max());

    /// Whether the lists still hold every pair within the radius (not the skin) of `positions`:
    /// the skin is positive, and no particle has moved more than half of it since they were
    /// listed (and forgetLists() was not called since).
    bool listsHold(const std::vector<Vec>& positions) const;
    /// The next listsHold() is false (a solver lists again after it wrote its state, so that a
    /// restart from that state lists the same pairs in the same order).
    void forgetLists() { listedCount_ = 0; }
    /// How many times the lists were made.
    long listings() const { return listings_; }
    /// Names the lists now held, unique over the process's searches and listings (0: none yet):
    /// a cache of what the lists hold keeps it to know when to form itself again.
    std::uint64_t listingId() const { return listingId_; }

    /// Neighbours j of particle i (j != i, distance < radius + skin), after findNeighbours();
    /// valid until the next findNeighbours().
    std::span<const Index> neighbours(std::size_t i) const {
        const Block& b = blockOf(i);
        const std::size_t end = i + 1 < b.last ? start_[i + 1] : b.count;
        return {b.entries + start_[i], end - start_[i]};
    }
    /// Total number of (i, j) entries: each pair counts twice.
    std::size_t entryCount() const { return entries_; }
    /// Where the list of particle i starts in all the lists one after the other (0 to
    /// entryCount()): a caller keeps one value per entry in an array of entryCount(), in the
    /// lists' order.
    std::size_t listOffset(std::size_t i) const { return blockOf(i).base + start_[i]; }

    /// Whether any direction is periodic (else separation() is r_i - r_j).
    bool anyPeriodic() const { return anyPeriodic_; }
    /// The period along direction k and its inverse, both 0 where it does not wrap: with them
    /// minimumImage() is separation()'s component without a branch (a component along a
    /// direction that does not wrap stays as it is, to the bit), for pair loops that run
    /// neighbours in vector lanes.
    double period(int k) const { return period_[k]; }
    double inversePeriod(int k) const { return invPeriod_[k]; }
    /// r_i - r_j, across periodic boundaries by the minimum image.
    Vec separation(const Vec& ri, const Vec& rj) const {
        Vec d = ri - rj;
        if (!anyPeriodic_) {
            return d;
        }
        for (int k = 0; k < Dim; ++k) {
            if (periodic_[k]) {
                d[k] = minimumImage(d[k], period_[k], invPeriod_[k]);
            }
        }
        return d;
    }

    /// Calls f(j) for every particle j within the radius of `point` (any point, after build()).
    template <class F>
    void forEachNeighbourOf(const Vec& point, const std::vector<Vec>& positions, F&& f) const;

    /// The permutation that sorts particles by cell (new i = old cellOrder()[i]), after build().
    const std::vector<Index>& cellOrder() const { return sortedIndex_; }

    /// The listing radius: the search radius plus the skin.
    double radius() const { return radius_; }
    std::size_t cellCount() const { return cellStart_.empty() ? 0 : cellStart_.size() - 1; }
    /// Bytes held by the search structures (capacity, not size).
    std::size_t memoryBytes() const;

private:
    std::array<long, Dim> cellCoordinates(const Vec& x) const;
    long linearCell(const std::array<long, Dim>& c) const;
    /// Where collectNeighbours() writes: `capacity` entries from `out`; once they do not hold
    /// what a scan writes, it only counts.
    struct Sink {
        Index* out = nullptr;
        std::size_t capacity = 0;
        bool overflowed = false;
        std::size_t largestRange = 0; ///< the most candidates one scan wrote or counted
    };
    /// Writes the neighbours of particle i into sink.out[count ...] (only kind-0 ones when
    /// `onlyActive`) and returns the new count. `sorted`: the positions in cell order.
    std::size_t collectNeighbours(std::size_t i, const Vec& xi, const Vec* sorted, Sink& sink,
                                  std::size_t count, bool onlyActive) const;
    /// nearActive_ from cellActive_: whether a kind-0 particle is in the stencil of each cell.
    void markCellsNearActive();
    void fillLists(const std::vector<Vec>& positions, const std::vector<std::int32_t>* kind,
                   std::size_t listed = std::numeric_limits<std::size_t>::max());

    /// The lists of particles [first, last) in one thread's buffer: `count` entries from
    /// `entries`.
    struct Block {
        std::size_t first = 0;
        std::size_t last = 0;
        const Index* entries = nullptr;
        std::size_t count = 0;
        std::size_t base = 0; ///< the entries of the blocks before this one
    };

    /// The block that holds particle i's list (a few blocks: one per thread).
    const Block& blockOf(std::size_t i) const {
        std::size_t t = 0;
        while (i >= blocks_[t].last) {
            ++t;
        }
        return blocks_[t];
    }

    double radius_; ///< the search radius plus the skin
    double radius2_;
    double skin_;
    /// Where the moving particles were when listed (with a skin), from listedOrigin_, in single
    /// precision: no further than listedError_ [m] from there.
    std::vector<Eigen::Matrix<float, Dim, 1>> listed_;
    Vec listedOrigin_ = Vec::Zero();
    double listedError_ = 0.0;
    std::vector<Index> moving_;   ///< the particles that can move: all but kind 1 (fixed walls)
    std::size_t listedCount_ = 0; ///< how many particles were listed
    long listings_ = 0;
    std::uint64_t listingId_ = 0;
    std::array<bool, Dim> periodic_{};
    bool anyPeriodic_ = false;
    Vec period_ = Vec::Zero();
    Vec invPeriod_ = Vec::Zero();
    Vec origin_ = Vec::Zero();
    Vec cellSize_ = Vec::Zero();
    Vec invCellSize_ = Vec::Zero();
    std::array<long, Dim> cells_{};

    std::vector<Index> cellOfParticle_;
    std::vector<Index> cellStart_; ///< particles of cell c: sortedIndex_[cellStart_[c] ..]
    std::vector<Index> sortedIndex_;
    bool inCellOrder_ = false;               ///< sortedIndex_ is the identity (adoptCellOrder)
    std::vector<Vec> sortedPosition_;        ///< positions in cell order, when they are not in it
    std::vector<std::uint8_t> sortedActive_; ///< kind 0, in cell order, when not in it
    std::vector<std::uint8_t> cellActive_;   ///< the cell holds a kind-0 particle
    std::vector<std::uint8_t> nearActive_;   ///< a cell of the cell's stencil holds one
    std::vector<std::uint8_t> active_;       ///< kind 0, by particle
    std::vector<Index> start_;  ///< where the list of particle i starts in its block's buffer
    std::vector<Block> blocks_; ///< one per thread of the last listing, by particle
    std::vector<std::vector<Index>> threadBuffers_; ///< each thread's block of lists
    std::size_t entries_ = 0;
};

template <int Dim>
template <class F>
void NeighbourSearch<Dim>::forEachNeighbourOf(const Vec& point, const std::vector<Vec>& positions,
                                              F&& f) const {
    const auto centre = cellCoordinates(point);
    std::array<long, Dim> c{};
    const auto visitCell = [&](const std::array<long, Dim>& cell) {
        const long lin = linearCell(cell);
        if (lin < 0) {
            return;
        }
        for (std::size_t s = cellStart_[lin]; s < cellStart_[lin + 1]; ++s) {
            const std::size_t j = sortedIndex_[s];
            if (separation(point, positions[j]).squaredNorm() < radius2_) {
                f(j);
            }
        }
    };
    constexpr long w = cellsPerRadius;
    if constexpr (Dim == 2) {
        for (long dy = -w; dy <= w; ++dy) {
            for (long dx = -w; dx <= w; ++dx) {
                c = {centre[0] + dx, centre[1] + dy};
                visitCell(c);
            }
        }
    } else {
        for (long dz = -w; dz <= w; ++dz) {
            for (long dy = -w; dy <= w; ++dy) {
                for (long dx = -w; dx <= w; ++dx) {
                    c = {centre[0] + dx, centre[1] + dy, centre[2] + dz};
                    visitCell(c);
                }
            }
        }
    }
}

extern template class NeighbourSearch<2>;
extern template class NeighbourSearch<3>;

} // namespace sluice::particles
