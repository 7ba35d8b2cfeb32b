// SPDX-License-Identifier: Apache-2.0
// parallel::Halo: with the ghosts it builds, every owned point finds on its own rank exactly
// the neighbours it has in the whole point set (plain and periodic), and refresh() gives the
// ghosts their owners' values.
#include "parallel/Decomposition.hpp"
#include "parallel/Halo.hpp"

#include "Points.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace sluice::parallel {
namespace {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

/// x - y, by the nearest image in the periodic directions.
template <int Dim>
Vec<Dim> separation(const Vec<Dim>& x, const Vec<Dim>& y,
                    const std::optional<particles::PeriodicDomain<Dim>>& domain) {
    Vec<Dim> r = x - y;
    for (int d = 0; d < Dim; ++d) {
        if (domain && domain->periodic[static_cast<std::size_t>(d)]) {
            const double L = domain->max[d] - domain->min[d];
            r[d] -= L * std::round(r[d] / L);
        }
    }
    return r;
}

template <int Dim>
std::set<std::int64_t> neighbours(const Vec<Dim>& x, const test::Points<Dim>& p, double radius,
                                  const std::optional<particles::PeriodicDomain<Dim>>& domain,
                                  std::int64_t self) {
    std::set<std::int64_t> ids;
    for (std::size_t j = 0; j < p.id.size(); ++j) {
        if (p.id[j] != self && separation<Dim>(x, p.position[j], domain).norm() < radius) {
            ids.insert(p.id[j]);
        }
    }
    return ids;
}

template <int Dim>
void ghostsHoldEveryNeighbour(const std::string& method, bool periodic, double jitter = 0.3) {
    SCOPED_TRACE(method + " in " + std::to_string(Dim) + "D" + (periodic ? ", periodic" : "") +
                 ", jitter " + std::to_string(jitter));
    const Communicator comm;
    constexpr long side = Dim == 2 ? 40 : 12;
    const double radius = 2.6; // the support and skin of a lattice of spacing 1
    std::optional<particles::PeriodicDomain<Dim>> domain;
    if (periodic) {
        particles::PeriodicDomain<Dim> d;
        d.min = Vec<Dim>::Constant(-0.5);
        d.max = Vec<Dim>::Constant(side - 0.5);
        d.periodic.fill(true);
        domain = d;
    }
    auto p = test::slice<Dim>(comm, side, jitter);
    Decomposition decomposition(comm, Dim, method);
    const auto destination = decomposition.partition(
        {p.position.data()->data(), p.position.size() * static_cast<std::size_t>(Dim)});
    const std::size_t owned = migrate(comm, destination, p.position, p.id);

    Halo<Dim> halo;
    halo.build(decomposition, p.position, owned, radius, domain);
    halo.appendGhosts(p.position, p.id);
    ASSERT_EQ(p.id.size(), owned + halo.ghostCount());
    if (comm.size() > 1) {
        EXPECT_GT(halo.ghostCount(), 0u);
    }
    // Ghosts are other ranks' points, each once.
    std::set<std::int64_t> mine(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(owned));
    std::set<std::int64_t> ghosts(p.id.begin() + static_cast<std::ptrdiff_t>(owned), p.id.end());
    EXPECT_EQ(ghosts.size(), halo.ghostCount());
    for (const auto g : ghosts) {
        EXPECT_EQ(mine.count(g), 0u);
    }
    // Every owned point's neighbours, among this rank's points, are its neighbours in the whole.
    const auto all = test::whole<Dim>(side, jitter);
    std::size_t missing = 0, checked = 0;
    for (std::size_t i = 0; i < owned; ++i) {
        const auto here = neighbours<Dim>(p.position[i], p, radius, domain, p.id[i]);
        const auto everywhere = neighbours<Dim>(p.position[i], all, radius, domain, p.id[i]);
        missing += here == everywhere ? 0 : 1;
        checked += everywhere.size();
    }
    EXPECT_EQ(missing, 0u);
    EXPECT_GT(checked, owned * (Dim == 2 ? 15 : 50));

    // refresh(): the ghosts' values are their owners' new ones.
    std::vector<double> value(p.id.size(), -1.0);
    for (std::size_t i = 0; i < owned; ++i) {
        value[i] = std::cos(static_cast<double>(p.id[i]));
    }
    halo.refresh(value);
    for (std::size_t i = owned; i < p.id.size(); ++i) {
        EXPECT_EQ(value[i], std::cos(static_cast<double>(p.id[i])));
    }
}

TEST(Halo, EveryOwnedPointFindsAllItsNeighboursOnItsRank) {
    for (const std::string method : {"rcb", "rib", "hsfc"}) {
        ghostsHoldEveryNeighbour<2>(method, false);
        ghostsHoldEveryNeighbour<3>(method, false);
    }
}

TEST(Halo, AnExactLatticeWhoseRowsLieOnTheCuts) {
    // particleGen's start states: whole rows of particles at a cut's coordinate.
    for (const std::string method : {"rcb", "rib", "hsfc"}) {
        ghostsHoldEveryNeighbour<2>(method, false, 0.0);
        ghostsHoldEveryNeighbour<3>(method, false, 0.0);
    }
}

TEST(Halo, PeriodicNeighboursAcrossTheDomainsEndsToo) {
    ghostsHoldEveryNeighbour<2>("rcb", true);
    ghostsHoldEveryNeighbour<3>("rcb", true);
    ghostsHoldEveryNeighbour<2>("hsfc", true);
}

} // namespace
} // namespace sluice::parallel
