// SPDX-License-Identifier: Apache-2.0
#pragma once
// Halo: the ghost particles of a rank, copies of the particles of other ranks within `width`
// of this rank's part of space, so that every pair loop finds all of an owned particle's
// neighbours on its own rank. A rank's arrays hold its owned particles first, [0, owned), and
// the ghosts after them.
//
// build() decides which owned particles each other rank needs: those within `width` of that
// rank's part (Decomposition::ranksTouching of the particle's box; with periodic directions, of
// the box's images one period away too). The particles are binned into cells `width` wide
// first, and only a cell whose widened box touches another rank asks again particle by
// particle, so a rank's interior costs one question per cell. When every owned particle lies
// in its rank's part (migrate() at the owner() of each), the ghosts hold every particle of
// another rank within `width` of an owned one: with width = the support radius plus the
// Verlet skin, every neighbour the lists can need until the next build.
//
// appendGhosts() then gives the ghosts all of a particle's fields; refresh() sends the owners'
// new values of some fields to their ghosts (after a stage that computed them from neighbours).
//
// migrate(): particles move to the rank that `destination` names; each rank keeps its others
// in their order and appends what it receives.

#include "parallel/Decomposition.hpp"
#include "parallel/Exchange.hpp"
#include "particles/NeighbourSearch.hpp"

#include <Eigen/Core>

#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace sluice::parallel {

template <int Dim>
class Halo {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;

    /// Collective. `position` holds the owned particles (ghosts, if any, are not read).
    void build(const Decomposition& decomposition, const std::vector<Vec>& position,
               std::size_t owned, double width,
               const std::optional<particles::PeriodicDomain<Dim>>& domain = {}) {
        owned_ = owned;
        sent_.clear();
        std::vector<int> destinations;
        const int self = decomposition.communicator().rank();
        // Owned particles by cell, in order of their first particle (reproducible).
        std::map<std::array<long, Dim>, std::vector<std::size_t>> cells;
        for (std::size_t i = 0; i < owned; ++i) {
            std::array<long, Dim> c{};
            for (int d = 0; d < Dim; ++d) {
                c[static_cast<std::size_t>(d)] =
                    static_cast<long>(std::floor(position[i][d] / width));
            }
            cells[c].push_back(i);
        }
        std::vector<int> ranks, all;
        for (const auto& [cell, members] : cells) {
            Vec lo, hi;
            for (int d = 0; d < Dim; ++d) {
                lo[d] = (static_cast<double>(cell[static_cast<std::size_t>(d)]) - 1.0) * width;
                hi[d] = (static_cast<double>(cell[static_cast<std::size_t>(d)]) + 2.0) * width;
            }
            remoteRanks(decomposition, lo, hi, domain, self, ranks);
            if (ranks.empty()) {
                continue;
            }
            for (const std::size_t i : members) {
                const Vec w = Vec::Constant(width);
                remoteRanks(decomposition, position[i] - w, position[i] + w, domain, self, all);
                for (const int r : all) {
                    sent_.push_back(i);
                    destinations.push_back(r);
                }
            }
        }
        plan_ = std::make_unique<ExchangePlan>(decomposition.communicator(), destinations);
    }

    std::size_t ownedCount() const { return owned_; }
    std::size_t ghostCount() const { return plan_ ? plan_->receiveCount() : 0; }
    /// Copies of owned particles this rank sends (a particle near two ranks counts twice).
    std::size_t sentCount() const { return sent_.size(); }

    /// Collective: the fields become [owned, ghosts], the ghosts' elements their owners'.
    template <class... T>
    void appendGhosts(std::vector<T>&... fields) const {
        sendRecords(*plan_, sent_, owned_, fields...);
    }

    /// Collective: the ghosts' elements of these fields become their owners' current ones.
    template <class... T>
    void refresh(std::vector<T>&... fields) const {
        std::vector<std::byte> out, in;
        pack(sent_, out, fields...);
        plan_->exchange(out, recordBytes<T...>(), in);
        unpack(in, owned_, fields...);
    }

private:
    /// The ranks other than `self` whose parts touch [lo, hi] or, in periodic directions, its
    /// images one period away (sorted, each once).
    static void remoteRanks(const Decomposition& decomposition, const Vec& lo, const Vec& hi,
                            const std::optional<particles::PeriodicDomain<Dim>>& domain, int self,
                            std::vector<int>& out) {
        out.clear();
        std::vector<int> touched;
        constexpr int images = Dim == 2 ? 9 : 27;
        for (int image = 0; image < images; ++image) {
            Vec shift = Vec::Zero();
            bool used = true;
            int code = image;
            for (int d = 0; d < Dim; ++d, code /= 3) {
                const int s = code % 3 - 1; // -1, 0, +1 periods
                if (s == 0) {
                    continue;
                }
                if (!domain || !domain->periodic[static_cast<std::size_t>(d)]) {
                    used = false;
                    break;
                }
                shift[d] = s * (domain->max[d] - domain->min[d]);
            }
            if (!used) {
                continue;
            }
            const Vec a = lo + shift, b = hi + shift;
            decomposition.ranksTouching(a.data(), b.data(), touched);
            for (const int r : touched) {
                if (r != self) {
                    out.push_back(r);
                }
            }
        }
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
    }

    std::size_t owned_ = 0;
    std::vector<std::size_t> sent_; ///< owned particles sent, in the plan's order
    std::unique_ptr<ExchangePlan> plan_;
};

/// Collective: the owned particles [0, owned) whose `destination` is another rank move there;
/// each rank keeps its others in order and appends the particles it receives. Returns the new
/// number of owned particles (the fields' new length).
template <class... T>
std::size_t migrate(const Communicator& comm, const std::vector<int>& destination,
                    std::vector<T>&... fields) {
    std::vector<std::size_t> leaving, staying;
    std::vector<int> to;
    for (std::size_t i = 0; i < destination.size(); ++i) {
        if (destination[i] == comm.rank()) {
            staying.push_back(i);
        } else {
            leaving.push_back(i);
            to.push_back(destination[i]);
        }
    }
    const ExchangePlan plan(comm, to);
    std::vector<std::byte> out, in;
    pack(leaving, out, fields...);
    plan.exchange(out, recordBytes<T...>(), in);
    // Keep the staying particles in order (an in-place gather: staying[k] >= k).
    const auto keep = [&](auto& field) {
        for (std::size_t k = 0; k < staying.size(); ++k) {
            field[k] = field[staying[k]];
        }
        field.resize(staying.size() + plan.receiveCount());
    };
    (keep(fields), ...);
    unpack(in, staying.size(), fields...);
    return staying.size() + plan.receiveCount();
}

} // namespace sluice::parallel
