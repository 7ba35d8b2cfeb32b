// SPDX-License-Identifier: Apache-2.0
#pragma once
// FunctionObjects: the `functions:` of system/sphDict, evaluated during the run and written as
// OpenFOAM does: postProcessing/<name>/<startTime>/<quantity>.dat, a `#` header (what the
// object measures, then `# Time` and the column names), then one row per evaluation, time
// first, values separated by spaces (nan where a value does not exist).
//
// An object is evaluated after every step, or with `writeInterval: T` after each step that
// passes a multiple of T (the value of that step, at its time). A fresh run starts the
// directory postProcessing/<name>/ anew and writes a first row at the start time. A restart
// at time T (startFrom: latestTime) leaves the rows up to T where they are, removes the later
// ones (and any directory of a start time from T on, left by a run it replaces), and writes
// from the first step after T into postProcessing/<name>/<T>/: the directories read in time
// order hold every evaluation once.
//
// Example specification (system/sphDict), one object of each type:
//   functions:
//     sensors: {type: probes, fields: [pressure], points: [[0.5, 0.1]], writeInterval: 0.01}
//     wall:    {type: wallPressure, points: [[4, 0.16]], normal: [-1, 0], radius: 0.005}
//     gauges:  {type: freeSurfaceGauge, points: [[0.5, 0]]}
//     front:   {type: surgeFront, direction: [1, 0]}
//     floor:   {type: forces, region: tank}
//     run:     {type: summary}

#include "postprocessing/FunctionObject.hpp"

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

namespace sluice::postprocessing {

/// Makes postProcessing/<name>/ (`dir`) ready for a run from startTime: a fresh run removes it;
/// a restart removes the start-time directories from startTime on and the rows after startTime
/// from the .dat files of the earlier ones, so that the restarted run's rows follow on.
void clearLaterOutput(const std::filesystem::path& dir, double startTime, bool restarted);

template <int Dim>
class FunctionObjects {
public:
    /// Builds the objects of `functions` (the `functions:` sub-dictionary of system/sphDict,
    /// empty: nothing to do), each checking its own keys; nothing is written before open().
    FunctionObjects(const core::Dictionary& functions, double startTime,
                    const std::vector<io::RegionRange>& regions, Physics<Dim> physics,
                    const std::optional<particles::PeriodicDomain<Dim>>& domain);
    /// Prepares postProcessing/ of `caseDir` for a run from `startTime` (see above); until
    /// then execute() evaluates the objects and writes nothing (checkCase).
    void open(const std::filesystem::path& caseDir, double startTime, bool restarted);
    /// postProcess: keeps only the object `name` (an InputError at `functions` naming the ones
    /// there are when it has none of that name) and prepares postProcessing/<name>/<firstTime>/:
    /// anew (append false, the first time processed) or to append rows to.
    void openForPostProcess(const std::string& name, const std::filesystem::path& caseDir,
                            double firstTime, bool append);
    ~FunctionObjects();

    bool empty() const { return entries_.empty(); }
    /// Evaluates the objects due at time t and appends their rows (flushed).
    void execute(double t, const particles::ParticleSet<Dim>& set, bool force = false);
    /// Whether an object is due at time t (execute() would evaluate it).
    bool due(double t, bool force = false) const;
    /// A parallel run's execute(), on every rank at once (solvers/common/ParallelParticles.hpp):
    /// an object whose rows are sums over particles (forces) is evaluated by each rank on its
    /// `local` particles, the first `owned` its own and the rest their ghosts, and its rows are
    /// added over the ranks by `sumOverRanks`; the others are evaluated on `gathered` (every
    /// rank's particles, on the rank that `writes`: rank 0). Only that rank writes rows.
    void executeParallel(double t, bool force, const particles::ParticleSet<Dim>& gathered,
                         const particles::ParticleSet<Dim>& local, std::size_t owned, bool writes,
                         const std::function<void(std::vector<double>&)>& sumOverRanks);
    /// The type of each object, for a solver that cannot give what one needs.
    std::vector<std::pair<std::string, std::string>> types() const;
    /// The mass of the fluid particles removed since t = 0 (solvers/common/Outflow.hpp).
    void setRemovedMass(double mass) { removedMass_ = mass; }

private:
    struct Entry {
        std::string name;
        std::string type;
        std::unique_ptr<FunctionObject<Dim>> object;
        double interval = 0.0;  ///< 0: every step
        long lastIndex = 0;     ///< floor(t / interval) of the last evaluation
        bool evaluated = false; ///< the first evaluation warns of columns without a value
        std::vector<std::ofstream> files;
        std::vector<std::filesystem::path> paths; ///< of files, for messages
    };
    /// Throws core::OutputError when e's file q has failed (a full disk).
    static void failIfNotWritten(const Entry& e, std::size_t q);
    /// The first evaluation's warning of columns that are nan (a point outside the fluid).
    static void warnOfMissingValues(const Entry& e, const std::vector<std::vector<double>>& rows,
                                    double t);
    /// The objects due at t: their rows from evaluate(entry), written where `writes`.
    template <class Evaluate>
    void run(double t, bool force, bool writes, Evaluate&& evaluate);
    /// Opens e's files in `out`: anew, with the header, or appending.
    static void openFiles(Entry& e, const std::filesystem::path& out, bool append);
    std::vector<Entry> entries_;
    const core::Dictionary functions_; ///< for the message of a name it does not have
    Physics<Dim> physics_;
    particles::NeighbourSearch<Dim> search_;
    particles::NeighbourSearch<Dim> localSearch_; ///< of a parallel rank's own particles
    double removedMass_ = 0.0;
};

extern template class FunctionObjects<2>;
extern template class FunctionObjects<3>;

} // namespace sluice::postprocessing
