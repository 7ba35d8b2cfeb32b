// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the log line reports and what counts as a blow-up, the same for every solver.
//
// A blow-up is, for any fluid particle: a non-finite position, velocity or density; a leak, a
// particle inside a wall (WallLeaks below); or a density error |rho / rho0 - 1| over 100 %.
// The message names the first bad particles. A particle that leaves the allowed region is not a
// blow-up: Outflow.hpp removes it.

#include "core/Strings.hpp"
#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"
#include "solvers/common/StepSolver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace sluice::solvers {

/// How a step's density error is measured: |rho/rho0 - 1| (a weakly compressible fluid), or
/// the compression max(0, rho/rho0 - 1) (an incompressible solver's summed density, whose
/// shortfall at a free surface is the kernel's cut-off, not an error).
enum class DensityError { absolute, compression };

/// Over the first `particles` of the set (a parallel run's owned ones; default all).
template <int Dim>
StepReport fluidReport(const particles::ParticleSet<Dim>& set, double rho0,
                       DensityError measure = DensityError::absolute,
                       std::size_t particles = std::numeric_limits<std::size_t>::max()) {
    StepReport r;
    double sum = 0.0;
    double speedSum = 0.0;
    double maxSpeed2 = 0.0;
    double maxError = 0.0;
    std::size_t count = 0;
    const auto n = static_cast<std::ptrdiff_t>(std::min(particles, set.size()));
#pragma omp parallel for schedule(static) reduction(+ : sum, speedSum, count) reduction(max : maxSpeed2, maxError)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (set.kindOf(i) != particles::Kind::fluid) {
            continue;
        }
        const double d = set.density[i] / rho0 - 1.0;
        const double e = measure == DensityError::absolute ? std::abs(d) : std::max(0.0, d);
        sum += e;
        ++count;
        maxError = std::max(maxError, e);
        const double speed2 = set.velocity[i].squaredNorm();
        speedSum += std::sqrt(speed2);
        maxSpeed2 = std::max(maxSpeed2, speed2);
    }
    r.maxSpeed = std::sqrt(maxSpeed2);
    r.meanSpeed = count ? speedSum / static_cast<double>(count) : 0.0;
    r.meanDensityError = count ? sum / static_cast<double>(count) : 0.0;
    r.maxDensityError = maxError;
    return r;
}

/// The fluid's height along gravity: the extent of the fluid particles' positions along -g plus
/// one spacing dx (each particle stands for a cell of it) [m]: dx without gravity, 0 without
/// fluid. The H of soundSpeed auto and of the hydrostatic pressure rho0 |g| H.
template <int Dim>
double fluidHeight(const particles::ParticleSet<Dim>& set,
                   const Eigen::Matrix<double, Dim, 1>& gravity, double dx) {
    const double g = gravity.norm();
    double low = std::numeric_limits<double>::max();
    double high = std::numeric_limits<double>::lowest();
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (set.kindOf(i) == particles::Kind::fluid) {
            const double height = g > 0.0 ? -gravity.dot(set.position[i]) / g : 0.0;
            low = std::min(low, height);
            high = std::max(high, height);
        }
    }
    return high >= low ? high - low + dx : 0.0;
}

/// The number of fluid particles (among the first `particles`).
template <int Dim>
std::size_t fluidCount(const particles::ParticleSet<Dim>& set,
                       std::size_t particles = std::numeric_limits<std::size_t>::max()) {
    std::size_t count = 0;
    const std::size_t n = std::min(particles, set.kind.size());
    for (std::size_t i = 0; i < n; ++i) {
        count += set.kindOf(i) == particles::Kind::fluid ? 1 : 0;
    }
    return count;
}

/// The leak check: a fluid particle a spacing or more behind a wall's surface has crossed it.
/// Its wall fraction is dx^d sum_walls W(r_aw) over dx^d sum W on a full lattice of spacing dx
/// around it: 0.5 on a flat wall's surface (half the kernel's support in the wall), 0.2 to 0.3
/// for a particle resting on it (dx / 2 off the surface), up to 0.65 in a right-angled corner
/// and 0.7 to 0.8 on the first wall layer (dx / 2 in), where a hard impact can press a particle
/// without a leak. The limit is the fraction one spacing behind the surface of a flat wall of
/// three layers, worked out for the case's kernel and h / dx: 0.92 for Wendland C2 at h / dx
/// 1.39, 0.91 for the cubic spline, 0.84 for the quintic spline (whose support of 3 h reaches
/// past three layers), 0.81 for Wendland C2 at h / dx 2. Inside a wall of three layers or more
/// the fraction is above it from a spacing deep to a spacing from the far side, so a particle
/// that crosses such a wall is caught on its way; a thinner wall may let one pass unseen.
template <int Dim, class Kernel>
class WallLeaks {
public:
    WallLeaks(const Kernel& W, double dx)
        : W_(W)
        , volume_(std::pow(dx, Dim)) {
        const int reach = static_cast<int>(std::ceil(W.supportRadius() / dx)) + 1;
        double full = 0.0;
        double behind = 0.0; // at (-dx, 0, 0), walls at x = -dx / 2, -3 dx / 2, -5 dx / 2
        for (int i = -reach; i <= reach; ++i) {
            for (int j = -reach; j <= reach; ++j) {
                for (int k = Dim == 3 ? -reach : 0; k <= (Dim == 3 ? reach : 0); ++k) {
                    const double lateral2 = double(j * j + k * k);
                    full += W.W(dx * std::sqrt(double(i * i) + lateral2));
                    if (i >= 0 && i < 3) {
                        const double along = i - 0.5; // wall site -(i + 1/2) dx to the point
                        behind += W.W(dx * std::sqrt(along * along + lateral2));
                    }
                }
            }
        }
        lattice_ = volume_ * full;
        limit_ = behind / full;
    }

    /// The wall fraction above which a fluid particle has leaked.
    double limit() const { return limit_; }

    /// Marks the fluid particles that have a wall particle in their neighbour list, the only
    /// ones whose wall fraction can be above zero; once for each listing of `search` (with a
    /// Verlet skin the lists last several steps), so that the check after a step walks only the
    /// lists that reach a wall. A cache of what the lists hold, hence const.
    void markNearWalls(const particles::ParticleSet<Dim>& set,
                       const particles::NeighbourSearch<Dim>& search) const {
        if (search.listingId() == markedListing_ && set.size() == nearWall_.size()) {
            return;
        }
        nearWall_.assign(set.size(), 0);
        const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t a = 0; a < n; ++a) {
            if (set.kindOf(a) != particles::Kind::fluid) {
                continue;
            }
            const auto list = search.neighbours(a);
            nearWall_[a] = std::any_of(list.begin(), list.end(), [&](auto b) {
                return set.kindOf(b) != particles::Kind::fluid;
            });
        }
        markedListing_ = search.listingId();
    }

    /// Whether fluid particle a may have wall neighbours (markNearWalls), so a wall fraction.
    bool nearWall(std::size_t a) const {
        return a >= nearWall_.size() || nearWall_[a] != 0;
    }

    /// The wall fraction of fluid particle a, from the neighbour lists of `search`.
    double wallFraction(const particles::ParticleSet<Dim>& set,
                        const particles::NeighbourSearch<Dim>& search, std::size_t a) const {
        double sum = 0.0;
        for (const auto b : search.neighbours(a)) {
            if (set.kindOf(b) != particles::Kind::fluid) {
                sum += W_.W(search.separation(set.position[a], set.position[b]).norm());
            }
        }
        return volume_ * sum / lattice_;
    }

private:
    Kernel W_;
    double volume_;
    double lattice_ = 1.0;
    double limit_ = 1.0;
    mutable std::vector<std::uint8_t> nearWall_;
    mutable std::uint64_t markedListing_ = 0; ///< NeighbourSearch::listingId() of nearWall_
};

/// What is wrong with fluid particle i, or nothing.
template <int Dim, class Kernel>
std::optional<std::string> whatIsWrong(const particles::ParticleSet<Dim>& set, double rho0,
                                       const WallLeaks<Dim, Kernel>& leaks,
                                       const particles::NeighbourSearch<Dim>& search,
                                       std::size_t i) {
    if (set.kindOf(i) != particles::Kind::fluid) {
        return std::nullopt;
    }
    if (!set.position[i].allFinite() || !set.velocity[i].allFinite() ||
        !std::isfinite(set.density[i])) {
        return "a value is not finite";
    }
    const double error = std::abs(set.density[i] / rho0 - 1.0);
    if (error > 1.0) {
        return "density error " + core::formatNumber(100.0 * error) + " %";
    }
    if (!leaks.nearWall(i)) {
        return std::nullopt;
    }
    if (const double f = leaks.wallFraction(set, search, i); f > leaks.limit()) {
        return "it is inside a wall (wall fraction " + core::formatNumber(f) + ", over " +
               core::formatNumber(leaks.limit()) +
               ", a spacing behind the surface): it leaked through the wall";
    }
    return std::nullopt;
}

/// The first few bad fluid particles (whatIsWrong), or nothing when the state is sound.
template <int Dim, class Kernel>
std::optional<std::string> diagnoseFluid(const particles::ParticleSet<Dim>& set, double rho0,
                                         const WallLeaks<Dim, Kernel>& leaks,
                                         const particles::NeighbourSearch<Dim>& search) {
    leaks.markNearWalls(set, search);
    std::size_t bad = 0;
    const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static) reduction(+ : bad)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        bad += whatIsWrong(set, rho0, leaks, search, static_cast<std::size_t>(i)) ? 1 : 0;
    }
    if (bad == 0) {
        return std::nullopt;
    }
    std::string found;
    int named = 0;
    for (std::size_t i = 0; i < set.size() && named < 3; ++i) {
        const auto what = whatIsWrong(set, rho0, leaks, search, i);
        if (!what) {
            continue;
        }
        ++named;
        std::string position;
        for (int k = 0; k < Dim; ++k) {
            position += (k ? ", " : "") + core::formatNumber(set.position[i][k]);
        }
        found += std::string(found.empty() ? "" : "; ") + "particle id " +
                 std::to_string(set.id[i]) + " at (" + position + ") m: " + *what;
    }
    return found;
}

} // namespace sluice::solvers
