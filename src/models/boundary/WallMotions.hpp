// SPDX-License-Identifier: Apache-2.0
#pragma once
// WallMotions: the moving-wall regions of a case whose motion is not constant
// (models/boundary/WallMotion.hpp), applied to their particles, found by the id ranges the
// particle file records for each region (io::RegionRange).

#include "io/ParticleFile.hpp"
#include "models/boundary/WallMotion.hpp"
#include "particles/ParticleSet.hpp"

#include <filesystem>
#include <optional>
#include <stdexcept>

namespace sluice::models {

template <int Dim>
class WallMotions {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;

    /// The non-constant motions of system/particleDict's movingWall regions; nothing when
    /// there are none (or no particleDict).
    static std::optional<WallMotions> fromCase(const std::filesystem::path& particleDict,
                                               const std::vector<io::RegionRange>& regions) {
        if (!std::filesystem::exists(particleDict)) {
            return std::nullopt;
        }
        WallMotions m;
        const auto dict = core::Dictionary::fromFile(particleDict);
        for (const auto& region : dict.dictList("regions")) {
            if (region.getOr<std::string>("kind", "fluid") != "movingWall" ||
                !region.has("motion")) {
                continue;
            }
            const auto motion = WallMotion::fromRegion(region, Dim);
            if (motion.type() == WallMotion::Type::constant) {
                continue;
            }
            const auto name = region.get<std::string>("name");
            const auto range = std::find_if(regions.begin(), regions.end(),
                                            [&](const auto& r) { return r.name == name; });
            if (range == regions.end()) {
                region.failWith("motion", "the particles of region '" + name +
                                              "' are not recorded in the start file; run "
                                              "particleGen again");
            }
            m.moving_.emplace_back(*range, motion);
        }
        if (m.moving_.empty()) {
            return std::nullopt;
        }
        return m;
    }

    /// v(t) for every moving particle.
    void setVelocity(particles::ParticleSet<Dim>& set, double t) const {
        apply(set, [&](std::size_t i, const WallMotion& m) {
            set.velocity[i] = m.velocity(t).template head<Dim>();
        });
    }
    /// The mean velocity over [t, t + dt], so that a drift moves the particles by the exact
    /// displacement.
    void setStepVelocity(particles::ParticleSet<Dim>& set, double t, double dt) const {
        apply(set, [&](std::size_t i, const WallMotion& m) {
            set.velocity[i] = m.displacement(t, t + dt).template head<Dim>() / dt;
        });
    }

    /// a(t) of every moving particle with a motion law, 0 for every other particle.
    void acceleration(const particles::ParticleSet<Dim>& set, double t,
                      std::vector<Vec>& out) const {
        out.assign(set.size(), Vec::Zero());
        apply(set, [&](std::size_t i, const WallMotion& m) {
            out[i] = m.acceleration(t).template head<Dim>();
        });
    }

private:
    template <class F>
    void apply(const particles::ParticleSet<Dim>& set, F&& f) const {
        const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            if (set.kindOf(i) != particles::Kind::movingWall) {
                continue;
            }
            for (const auto& [range, motion] : moving_) {
                if (range.contains(set.id[i])) {
                    f(static_cast<std::size_t>(i), motion);
                    break;
                }
            }
        }
    }

    std::vector<std::pair<io::RegionRange, WallMotion>> moving_;
};

} // namespace sluice::models
