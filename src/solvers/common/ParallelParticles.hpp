// SPDX-License-Identifier: Apache-2.0
#pragma once
// ParallelParticles: a solver's particles on the MPI ranks of `-parallel` (doc/parallel.md).
// Each rank holds the particles it owns, [0, owned()), and after them the ghosts, copies of
// the particles of other ranks within the halo width (the support radius plus the Verlet skin)
// of its part of space (parallel/Halo.hpp). The pair loops run over the owned particles; a
// stage that computes a value from neighbours is followed by refresh() of that value, so that
// a ghost always holds its owner's state and the per-particle stages (kick, drift, density,
// equation of state) give it its owner's new values without any exchange.
//
// At each new listing (when the Verlet lists no longer hold on some rank) the ghosts are
// dropped, the owned particles move to the rank that owns their place (Zoltan's cuts; new cuts
// when the largest rank holds more than maxImbalance times the mean), the solver puts them in
// cell order, and the ghosts are built again.
//
// system/decomposeDict (optional; every key has a default):
//   method: rcb          # rcb | rib | hsfc (Zoltan's geometric partitioners)
//   maxImbalance: 1.1    # the largest rank's particles over the mean that triggers new cuts
//   numberOfSubdomains: 4  # the ranks runParallel starts; a run on another number warns

#include "core/Log.hpp"
#include "core/OutputError.hpp"
#include "core/Strings.hpp"
#include "core/Time.hpp"
#include "io/TimeDirectories.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/Decomposition.hpp"
#include "parallel/Halo.hpp"
#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"
#include "solvers/common/Diagnostics.hpp"
#include "solvers/common/Outflow.hpp"
#include "solvers/common/StepSolver.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sluice::solvers {

/// Whether this process writes the case's files that are not a rank's own (the log's files,
/// postProcessing/): a serial run, or rank 0 of a parallel one.
inline bool writesCaseFiles(bool parallel) {
    return !parallel || parallel::Communicator().isMaster();
}

struct DecomposeSettings {
    std::string method = "rcb";
    double maxImbalance = 1.1;
    /// How many ranks etc/RunFunctions' runParallel starts (the solver runs on mpirun's).
    std::optional<int> subdomains;
    std::string file; ///< the file read, or "" for the defaults

    /// <caseDir>/system/decomposeDict, or the defaults when it does not exist.
    static DecomposeSettings read(const std::filesystem::path& caseDir);
};

template <int Dim>
class ParallelParticles {
public:
    using Set = particles::ParticleSet<Dim>;

    ParallelParticles(const DecomposeSettings& settings, double haloWidth,
                      std::optional<particles::PeriodicDomain<Dim>> domain)
        : settings_(settings)
        , decomposition_(comm_, Dim, settings.method)
        , width_(haloWidth)
        , domain_(std::move(domain)) {
        if (settings.subdomains && *settings.subdomains != comm_.size() && comm_.isMaster()) {
            core::warning(settings.file + ": numberOfSubdomains is " +
                          std::to_string(*settings.subdomains) + ", the run has " +
                          std::to_string(comm_.size()) + " ranks: the case is decomposed for " +
                          std::to_string(comm_.size()));
        }
    }

    const parallel::Communicator& communicator() const { return comm_; }
    std::size_t owned() const { return owned_; }
    std::size_t ghosts() const { return halo_.ghostCount(); }

    /// Every rank holds the whole case (read from its start file): each keeps an equal slice
    /// of it, then the particles go to the ranks of the first cuts. `fields` follow the
    /// particles.
    template <class... T>
    void distribute(Set& set, std::vector<T>&... fields) {
        const std::size_t n = set.size();
        const auto r = static_cast<std::size_t>(comm_.rank());
        const auto p = static_cast<std::size_t>(comm_.size());
        std::vector<std::size_t> slice;
        for (std::size_t i = n * r / p; i < n * (r + 1) / p; ++i) {
            slice.push_back(i);
        }
        set.keep(slice, buffer_);
        (buffer_.apply(fields, slice), ...);
        owned_ = set.size();
        moveToOwners(set, true, fields...);
        firstMigration_ = migrated_; // the particles of the file's slices are not migrations
    }

    /// Before a listing: drops the ghosts and moves the owned particles to the rank that owns
    /// their place (new cuts first when the load is out of balance).
    template <class... T>
    void migrate(Set& set, std::vector<T>&... fields) {
        set.resize(owned_);
        (fields.resize(owned_), ...);
        const double largest = comm_.max(static_cast<double>(owned_));
        const double mean =
            static_cast<double>(comm_.sum(static_cast<std::int64_t>(owned_))) / comm_.size();
        imbalance_ = mean > 0.0 ? largest / mean : 1.0;
        moveToOwners(set, imbalance_ > settings_.maxImbalance, fields...);
    }

    /// After the owned particles were put in their order: the ghosts appended to them.
    template <class... T>
    void appendGhosts(Set& set, std::vector<T>&... fields) {
        halo_.build(decomposition_, set.position, owned_, width_, domain_);
        halo_.appendGhosts(set.position, set.velocity, set.density, set.pressure, set.mass,
                           set.kind, set.id, fields...);
        ghostTotal_ = comm_.sum(static_cast<std::int64_t>(halo_.ghostCount()));
    }

    /// The ghosts' elements of these fields become their owners'.
    template <class... T>
    void refresh(std::vector<T>&... fields) const {
        halo_.refresh(fields...);
    }

    /// Collective: every rank's owned particles, in rank order, in `all` on rank 0 (the
    /// others' `all` is left empty).
    void gatherOnMaster(const Set& set, Set& all) const {
        std::vector<std::size_t> mine(owned_);
        for (std::size_t i = 0; i < owned_; ++i) {
            mine[i] = i;
        }
        gatherOnMaster(set, mine, all);
    }

    /// Collective: the particles `mine` of every rank, in rank order, in `all` on rank 0.
    void gatherOnMaster(const Set& set, const std::vector<std::size_t>& mine, Set& all) const {
        std::vector<std::byte> bytes;
        parallel::pack(mine, bytes, set.position, set.velocity, set.density, set.pressure, set.mass,
                       set.kind, set.id);
        const std::vector<std::byte> in = comm_.gatherOnMaster(bytes);
        all.resize(0);
        if (comm_.isMaster()) {
            all.resize(in.size() / recordBytes);
            parallel::unpack(in, 0, all.position, all.velocity, all.density, all.pressure, all.mass,
                             all.kind, all.id);
        }
    }

    /// The function objects (postprocessing/FunctionObjects.hpp) of a parallel run at time t:
    /// when one is due, rank 0 evaluates it on every rank's particles and writes its rows, or,
    /// for an object whose rows are sums over particles (forces), each rank on its own and the
    /// rows are added. A failure (a full disk) is an OutputError on every rank.
    template <class Functions>
    void executeFunctions(Functions& functions, double t, const Set& set, bool force = false) {
        if (!functions.due(t, force)) {
            return;
        }
        // A position that is not finite would stop one rank's neighbour search alone: agreed
        // first, it is the step's blow-up on every rank (the last good state is written).
        bool finite = true;
        for (std::size_t i = 0; i < owned_ && finite; ++i) {
            finite = set.position[i].allFinite();
        }
        if (comm_.any(!finite)) {
            throw CollectiveError("a particle's position is not finite (the function objects "
                                  "at t = " +
                                  core::formatNumber(t) + " s)");
        }
        gatherOnMaster(set, gathered_);
        std::optional<std::string> failure;
        const auto sum = [&](std::vector<double>& row) {
            for (double& v : row) {
                v = comm_.sum(v);
            }
        };
        try {
            functions.executeParallel(t, force, gathered_, set, owned_, comm_.isMaster(), sum);
        } catch (const core::OutputError& e) {
            failure = e.what(); // rank 0's files, after every object's (collective) sums
        }
        if (const auto message = comm_.first(failure)) {
            throw core::OutputError(*message);
        }
    }

    /// Collective: the owned fluid particles that left `outflow`'s allowed region go, as in a
    /// serial run (solvers/common/Outflow.hpp): rank 0 records every rank's (its file, its
    /// warning, the totals, which it gives the others), each rank keeps its other owned
    /// particles in order with their `fields`, and the ghosts are dropped: the caller lists
    /// again. Returns whether any particle went.
    template <class... T>
    bool removeEscaped(Outflow<Dim>& outflow, Set& set, double t, std::vector<T>&... fields) {
        std::vector<std::size_t> leaving, kept;
        for (std::size_t i = 0; i < owned_; ++i) {
            (outflow.escapes(set, i) ? leaving : kept).push_back(i);
        }
        if (comm_.sum(static_cast<std::int64_t>(leaving.size())) == 0) {
            outflow.clearStepWarning();
            return false;
        }
        Set escaped;
        gatherOnMaster(set, leaving, escaped);
        std::optional<std::string> failure;
        double totals[2] = {0.0, 0.0};
        if (comm_.isMaster()) {
            try {
                outflow.remove(escaped, t); // all of them leave: their rows, the warning
            } catch (const std::exception& e) {
                failure = e.what();
            }
            totals[0] = static_cast<double>(outflow.totals().count);
            totals[1] = outflow.totals().mass;
        }
        MPI_Bcast(totals, 2, MPI_DOUBLE, 0, comm_.handle());
        if (!comm_.isMaster()) {
            outflow.setTotals({static_cast<long>(totals[0]), totals[1]});
        }
        if (const auto message = comm_.first(failure)) {
            throw core::OutputError(*message);
        }
        set.resize(owned_);
        (fields.resize(owned_), ...);
        set.keep(kept, buffer_);
        (buffer_.apply(fields, kept), ...);
        owned_ = kept.size();
        return true;
    }

    /// A rank's report (over its owned fluid particles, `fluid` of them) made the run's.
    StepReport combine(const StepReport& mine, std::size_t fluid) const {
        StepReport r = mine;
        const auto total = comm_.sum(static_cast<std::int64_t>(fluid));
        const auto f = static_cast<double>(fluid);
        const double n = total > 0 ? static_cast<double>(total) : 1.0;
        r.maxSpeed = comm_.max(mine.maxSpeed);
        r.meanSpeed = comm_.sum(mine.meanSpeed * f) / n;
        r.meanDensityError = comm_.sum(mine.meanDensityError * f) / n;
        r.maxDensityError = comm_.max(mine.maxDensityError);
        return r;
    }

    /// For the log: ranks, method, imbalance, halo.
    std::string describe() const {
        return std::to_string(comm_.size()) + " ranks (" + settings_.method +
               (settings_.file.empty() ? std::string(", the default") : ", " + settings_.file) +
               "), imbalance " + core::formatNumber(imbalance_) + ", ghosts " +
               std::to_string(ghostTotal_) + ", repartitions " + std::to_string(repartitions_);
    }
    /// For a step's log line: the load imbalance, the ghosts on all ranks together and the
    /// particles that changed rank since the first cuts.
    std::string logFields() const {
        char text[160];
        std::snprintf(text, sizeof text, "  imbalance = %.3f  ghosts = %lld  migrated = %lld",
                      imbalance_, static_cast<long long>(ghostTotal_),
                      static_cast<long long>(migrated_ - firstMigration_));
        return text;
    }
    double imbalance() const { return imbalance_; }
    long repartitions() const { return repartitions_; }

private:
    template <class... T>
    void moveToOwners(Set& set, bool newCuts, std::vector<T>&... fields) {
        std::vector<int> destination(owned_);
        if (newCuts) {
            destination =
                decomposition_.partition({reinterpret_cast<const double*>(set.position.data()),
                                          owned_ * static_cast<std::size_t>(Dim)});
            ++repartitions_;
        } else {
            for (std::size_t i = 0; i < owned_; ++i) {
                destination[i] = decomposition_.owner(set.position[i].data());
            }
        }
        for (int& d : destination) {
            // A position that is not finite has no owner: it stays, and the step's blow-up
            // check names it.
            d = d >= 0 && d < comm_.size() ? d : comm_.rank();
        }
        std::int64_t leaving = 0;
        for (const int d : destination) {
            leaving += d == comm_.rank() ? 0 : 1;
        }
        migrated_ += comm_.sum(leaving);
        owned_ = parallel::migrate(comm_, destination, set.position, set.velocity, set.density,
                                   set.pressure, set.mass, set.kind, set.id, fields...);
    }

    parallel::Communicator comm_;
    DecomposeSettings settings_;
    parallel::Decomposition decomposition_;
    parallel::Halo<Dim> halo_;
    Set gathered_; ///< rank 0: every rank's particles, for the function objects
    static constexpr std::size_t recordBytes =
        parallel::recordBytes<typename Set::Vec, typename Set::Vec, double, double, double,
                              std::int32_t, std::int64_t>();
    particles::GatherBuffer buffer_;
    double width_;
    std::optional<particles::PeriodicDomain<Dim>> domain_;
    std::size_t owned_ = 0;
    double imbalance_ = 1.0;
    long repartitions_ = -1; ///< the first cuts are not a repartition
    std::int64_t ghostTotal_ = 0;
    std::int64_t migrated_ = 0;
    std::int64_t firstMigration_ = 0;
};

/// A time directory written by every rank at once: each its first `count` particles as a
/// piece of particles.pvtp (io::writeParticlePiece) into one staging directory, which rank 0
/// then lists in the .pvd and renames into place (io::publishTimeDirectory), so that a time
/// directory appears whole or not at all, as a serial run's does. A failure on any rank is an
/// OutputError on every rank, and the staging directory is removed.
template <int Dim>
void writeParallelTimeDirectory(const parallel::Communicator& comm,
                                const std::filesystem::path& caseDir, double time,
                                const particles::ParticleSet<Dim>& set, std::size_t count,
                                double particleSpacing, const io::Extras& extras) {
    const std::string tag = *comm.first(
        comm.isMaster() ? std::optional<std::string>(std::to_string(::getpid())) : std::nullopt);
    std::optional<std::string> failure;
    std::filesystem::path staging;
    const auto agree = [&] {
        if (const auto message = comm.first(failure)) {
            if (comm.isMaster() && !staging.empty()) {
                std::error_code ignored;
                std::filesystem::remove_all(staging, ignored);
            }
            throw core::OutputError(*message);
        }
    };
    try {
        if (comm.isMaster()) {
            staging = io::stagingDirectory(caseDir, time, tag);
        }
    } catch (const std::exception& e) {
        failure = e.what();
    }
    agree();
    staging = caseDir / ("." + core::timeName(time) + ".tmp-" + tag);
    try {
        io::writeParticlePiece<Dim>(staging / "particles.pvtp", set, count, time, particleSpacing,
                                    extras, comm.rank(), comm.size());
    } catch (const std::exception& e) {
        failure = e.what();
    }
    agree();
    try {
        if (comm.isMaster()) {
            io::publishTimeDirectory(caseDir, staging, time);
        }
    } catch (const std::exception& e) {
        failure = e.what();
    }
    staging.clear(); // publishing removes it on failure
    agree();
}

/// What both solvers do whether they run serially (`parallel` null) or on ranks.
/// The particles of the run, all and fluid: this rank's first `owned`, over every rank.
template <int Dim>
std::pair<std::size_t, std::size_t> runParticleCounts(const ParallelParticles<Dim>* parallel,
                                                      const particles::ParticleSet<Dim>& set,
                                                      std::size_t owned) {
    auto fluid = static_cast<std::int64_t>(fluidCount(set, owned));
    auto all = static_cast<std::int64_t>(owned);
    if (parallel) {
        fluid = parallel->communicator().sum(fluid);
        all = parallel->communicator().sum(all);
    }
    return {static_cast<std::size_t>(all), static_cast<std::size_t>(fluid)};
}

/// The time directory of a state: io::writeTimeDirectory, or every rank's owned particles.
template <int Dim>
void writeRunState(const ParallelParticles<Dim>* parallel, const std::filesystem::path& caseDir,
                   double time, const particles::ParticleSet<Dim>& set, std::size_t owned,
                   double particleSpacing, const io::Extras& extras) {
    if (parallel) {
        writeParallelTimeDirectory<Dim>(parallel->communicator(), caseDir, time, set, owned,
                                        particleSpacing, extras);
    } else {
        io::writeTimeDirectory<Dim>(caseDir, time, set, particleSpacing, extras);
    }
}

/// The function objects due at t: serially, or as ParallelParticles::executeFunctions.
template <int Dim, class Functions>
void executeRunFunctions(ParallelParticles<Dim>* parallel, Functions& functions, double t,
                         const particles::ParticleSet<Dim>& set, bool force) {
    if (parallel) {
        parallel->executeFunctions(functions, t, set, force);
    } else {
        functions.execute(t, set, force);
    }
}

} // namespace sluice::solvers
