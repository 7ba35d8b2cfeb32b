// SPDX-License-Identifier: Apache-2.0
#pragma once
// Outflow: the region the fluid may occupy, and the removal of fluid particles that leave it
// (a splash over an open side, a jet through the domain's bounds), so that a droplet does not
// end a run. doc/case-format.md, "Particles that leave the allowed region", states the rule:
//
//   - with a `domain:` in system/sphDict, the domain extended by three support radii along each
//     non-periodic direction (a periodic direction has no bound);
//   - otherwise the box of the case's first particles, fluid and wall, extended on every side by
//     half its size plus three support radii.
//
// The region is worked out once, when a run starts from particles that do not record one
// (0/particles.vtp from particleGen), and written into every time directory's field data
// (allowedRegionMinX ... allowedRegionMaxZ), so a restart from any time keeps the region of the
// run's start; the counts of removed particles and mass travel with it (removedParticles,
// removedMass). A fluid particle outside the region at the end of a step, with a finite state,
// is removed: the log says so (a "particles removed" warning), the summary function object's
// removedMass column adds up its mass, and postProcessing/removedParticles/<startTime>/
// removedParticles.dat gets a row with the time, id, position, velocity and mass. A particle that
// crosses a wall is not an outflow: Diagnostics.hpp's leak check stops the run.

#include "core/OutputError.hpp"
#include "core/Strings.hpp"
#include "core/Time.hpp"
#include "io/ParticleFile.hpp"
#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"
#include "postprocessing/FunctionObjects.hpp"
#include "solvers/common/StepSolver.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace sluice::solvers {

template <int Dim>
class Outflow {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;

    struct Box {
        Vec min;
        Vec max;
        bool contains(const Vec& x) const {
            return (x.array() >= min.array()).all() && (x.array() <= max.array()).all();
        }
    };
    /// What has been removed since the run's start (t = 0), over restarts.
    struct Totals {
        long count = 0;
        double mass = 0.0; ///< [kg (2D: kg/m)]
    };

    /// The region of the start file's field data (`extras`), or else the rule's for the start
    /// particles. removedParticles.dat goes into caseDir's postProcessing (no caseDir: nowhere,
    /// for checkCase); a restart keeps the rows of the earlier runs up to its start time
    /// (postprocessing::clearLaterOutput).
    Outflow(const particles::ParticleSet<Dim>& start, double startTime, const io::Extras& extras,
            double supportRadius, const std::optional<particles::PeriodicDomain<Dim>>& domain,
            bool restarted, const std::filesystem::path& caseDir = {})
        : startTime_(startTime) {
        if (const auto stored = storedRegion(extras)) {
            box_ = *stored;
            origin_ = "as recorded in the start file";
        } else {
            box_ = ruleRegion(start, supportRadius, domain);
            origin_ = domain ? "the domain and three support radii"
                             : "the start particles' box, half its size and three support "
                               "radii on every side";
        }
        const auto& values = extras.fieldValues;
        if (const auto c = values.find("removedParticles"); c != values.end()) {
            totals_.count = static_cast<long>(c->second);
        }
        if (const auto m = values.find("removedMass"); m != values.end()) {
            totals_.mass = m->second;
        }
        if (!caseDir.empty()) {
            dir_ = caseDir / "postProcessing" / "removedParticles";
            postprocessing::clearLaterOutput(dir_, startTime_, restarted);
        }
    }

    const Box& region() const { return box_; }
    const Totals& totals() const { return totals_; }
    /// Restores the totals of a kept state (the one a blow-up writes).
    void restore(const Totals& totals) { totals_ = totals; }

    /// For the banner.
    std::string describe() const {
        return "allowed region " + point(box_.min) + " to " + point(box_.max) + " m (" + origin_ +
               "); fluid particles that leave it are removed";
    }

    /// Whether particle i is fluid outside the region, with a finite state.
    bool escapes(const particles::ParticleSet<Dim>& set, std::size_t i) const {
        // A state that is not finite is a blow-up (Diagnostics.hpp), not an outflow.
        return set.kindOf(i) == particles::Kind::fluid && set.position[i].allFinite() &&
               set.velocity[i].allFinite() && !box_.contains(set.position[i]);
    }

    /// How many of the first `count` particles are fluid outside the region (with a finite
    /// state), without removing them.
    std::size_t escaping(const particles::ParticleSet<Dim>& set, std::size_t count) const {
        std::size_t leaving = 0;
        const std::size_t n = std::min(count, set.size());
        for (std::size_t i = 0; i < n; ++i) {
            leaving += escapes(set, i) ? 1 : 0;
        }
        return leaving;
    }

    /// Finds the fluid particles outside the region with a finite state; when there are any,
    /// records them (the totals, the file, stepWarning()) and returns the indices of all the
    /// other particles, in order, for ParticleSet::keep. Nothing when none left.
    std::optional<std::vector<std::size_t>> remove(const particles::ParticleSet<Dim>& set,
                                                   double t) {
        stepWarning_.reset();
        std::size_t leaving = 0;
        const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static) reduction(+ : leaving)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            leaving += escapes(set, static_cast<std::size_t>(i)) ? 1 : 0;
        }
        if (leaving == 0) {
            return std::nullopt;
        }
        std::vector<std::size_t> kept;
        kept.reserve(set.size() - leaving);
        std::string listed;
        double mass = 0.0;
        for (std::size_t i = 0; i < set.size(); ++i) {
            if (!escapes(set, i)) {
                kept.push_back(i);
                continue;
            }
            mass += set.mass[i];
            writeRow(set, i, t);
            if (listed.size() < 400) {
                listed += std::string(listed.empty() ? "" : "; ") + "id " +
                          std::to_string(set.id[i]) + " at " + point(set.position[i]) +
                          " m, beyond " + sideLeft(set.position[i]);
            }
        }
        totals_.count += static_cast<long>(leaving);
        totals_.mass += mass;
        stepWarning_ = StepWarning{
            "particles removed",
            std::to_string(leaving) + " fluid particle" + (leaving == 1 ? "" : "s") +
                " left the allowed region and " + (leaving == 1 ? "was" : "were") + " removed (" +
                listed + "); " + std::to_string(totals_.count) + " so far, mass " +
                core::formatNumber(totals_.mass) + (Dim == 2 ? " kg/m" : " kg")};
        return kept;
    }

    /// What the other ranks of a parallel run do where rank 0 removes (ParallelParticles.hpp):
    /// the run's totals, as rank 0 has them, and no row or warning of their own.
    void setTotals(const Totals& totals) {
        totals_ = totals;
        stepWarning_.reset();
    }
    /// No removal this step (the warning of the last one is cleared).
    void clearStepWarning() {
        stepWarning_.reset();
    }

    /// The removals of the last step, for the step's report.
    const std::optional<StepWarning>& stepWarning() const {
        return stepWarning_;
    }

    /// The region and the totals, into a time directory's field data.
    void addTo(io::Extras& e, const Totals& totals) const {
        for (int k = 0; k < Dim; ++k) {
            e.fieldValues[key("Min", k)] = box_.min[k];
            e.fieldValues[key("Max", k)] = box_.max[k];
        }
        e.fieldValues["removedParticles"] = static_cast<double>(totals.count);
        e.fieldValues["removedMass"] = totals.mass;
    }

    /// The rule's region (the header's), without a recorded one.
    static Box ruleRegion(const particles::ParticleSet<Dim>& start, double supportRadius,
                          const std::optional<particles::PeriodicDomain<Dim>>& domain) {
        Box box{Vec::Constant(std::numeric_limits<double>::max()),
                Vec::Constant(std::numeric_limits<double>::lowest())};
        for (const auto& x : start.position) {
            box.min = box.min.cwiseMin(x);
            box.max = box.max.cwiseMax(x);
        }
        const Vec margin = 0.5 * (box.max - box.min) + Vec::Constant(3.0 * supportRadius);
        box.min -= margin;
        box.max += margin;
        if (domain) {
            for (int k = 0; k < Dim; ++k) {
                const bool open = !domain->periodic[k];
                box.min[k] = open ? domain->min[k] - 3.0 * supportRadius
                                  : std::numeric_limits<double>::lowest();
                box.max[k] = open ? domain->max[k] + 3.0 * supportRadius
                                  : std::numeric_limits<double>::max();
            }
        }
        return box;
    }

private:
    static constexpr std::array<const char*, 3> axes{"X", "Y", "Z"};

    static std::string key(const char* end, int k) {
        return std::string("allowedRegion") + end + axes[static_cast<std::size_t>(k)];
    }

    static std::optional<Box> storedRegion(const io::Extras& e) {
        Box box;
        for (int k = 0; k < Dim; ++k) {
            const auto lo = e.fieldValues.find(key("Min", k));
            const auto hi = e.fieldValues.find(key("Max", k));
            if (lo == e.fieldValues.end() || hi == e.fieldValues.end()) {
                return std::nullopt;
            }
            box.min[k] = lo->second;
            box.max[k] = hi->second;
        }
        return box;
    }

    /// The sides of the region x is beyond, named as boxWalls' open sides are: "ymax", or
    /// "xmin+ymax" past a corner.
    std::string sideLeft(const Vec& x) const {
        std::string side;
        for (int k = 0; k < Dim; ++k) {
            const std::string axis(1, static_cast<char>('x' + k));
            if (x[k] < box_.min[k] || x[k] > box_.max[k]) {
                side += (side.empty() ? "" : "+") + axis + (x[k] < box_.min[k] ? "min" : "max");
            }
        }
        return side;
    }

    void writeRow(const particles::ParticleSet<Dim>& set, std::size_t i, double t) {
        if (dir_.empty()) {
            return;
        }
        if (!file_.is_open()) {
            const auto dir = dir_ / core::timeName(startTime_);
            std::filesystem::create_directories(dir);
            file_.open(dir / "removedParticles.dat");
            file_ << "# Fluid particles removed for leaving the allowed region " << point(box_.min)
                  << " to " << point(box_.max) << " m (doc/case-format.md)\n# Time id";
            for (const char* field : {"", "U"}) {
                for (int k = 0; k < Dim; ++k) {
                    file_ << " " << field << static_cast<char>('x' + k);
                }
            }
            file_ << " mass\n";
        }
        file_ << core::formatNumber(t) << " " << set.id[i];
        for (const auto* field : {&set.position[i], &set.velocity[i]}) {
            for (int k = 0; k < Dim; ++k) {
                file_ << " " << core::formatNumber((*field)[k]);
            }
        }
        file_ << " " << core::formatNumber(set.mass[i]) << "\n";
        file_.flush();
        if (!file_) {
            throw core::OutputError(
                "cannot write " +
                (dir_ / core::timeName(startTime_) / "removedParticles.dat").string() +
                ": the disk is full or a file size limit was reached");
        }
    }

    static std::string point(const Vec& x) {
        std::string s = "(";
        for (int k = 0; k < Dim; ++k) {
            const double v = x[k];
            s += (k ? ", " : "") + (std::abs(v) > 1e300 ? std::string(v < 0 ? "-inf" : "inf")
                                                        : core::formatNumber(v));
        }
        return s + ")";
    }

    double startTime_;
    Box box_;
    std::string origin_;
    Totals totals_;
    std::filesystem::path dir_;
    std::ofstream file_;
    std::optional<StepWarning> stepWarning_;
};

/// The last step's removals (a warning) and the totals, into a step's report.
template <int Dim>
void addOutflow(const Outflow<Dim>& outflow, StepReport& r) {
    if (outflow.stepWarning()) {
        r.warnings.push_back(*outflow.stepWarning());
    }
    r.removedParticles = outflow.totals().count;
    r.removedMass = outflow.totals().mass;
}

} // namespace sluice::solvers
