// SPDX-License-Identifier: Apache-2.0
#include "FunctionObjects.hpp"

#include "core/InputError.hpp"
#include "core/Log.hpp"
#include "core/OutputError.hpp"
#include "core/Strings.hpp"
#include "core/Time.hpp"
#include "postprocessing/FunctionObjectTypes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

namespace sluice::postprocessing {

namespace fs = std::filesystem;

namespace {

std::string number(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.12g", x);
    return buffer;
}

/// The time of a row ("# ..." lines and blank ones have none).
std::optional<double> rowTime(const std::string& line) {
    if (line.empty() || line[0] == '#') {
        return std::nullopt;
    }
    return std::stod(line);
}

/// Removes the rows after `time` from a .dat file (atomically: a copy renamed over it), and a
/// last row without its newline (a run killed while writing it).
void trimAfter(const fs::path& file, double time) {
    std::ifstream in(file);
    const fs::path tmp = file.string() + ".tmp";
    std::ofstream out(tmp);
    std::string line;
    const double tolerance = 1e-12 * std::max(1.0, std::abs(time));
    while (std::getline(in, line)) {
        if (in.eof()) {
            break; // no newline: the row was cut short
        }
        const auto t = rowTime(line);
        if (!t || *t <= time + tolerance) {
            out << line << "\n";
        }
    }
    out.close();
    fs::rename(tmp, file);
}

long intervalIndex(double t, double interval) {
    return static_cast<long>(std::floor(t / interval + 1e-9));
}

} // namespace

template <int Dim>
FunctionObjects<Dim>::FunctionObjects(const core::Dictionary& functions, double startTime,
                                      const std::vector<io::RegionRange>& regions,
                                      Physics<Dim> physics,
                                      const std::optional<particles::PeriodicDomain<Dim>>& domain)
    : functions_(functions)
    , physics_(std::move(physics))
    , search_(physics_.supportRadius, domain)
    , localSearch_(physics_.supportRadius, domain) {
    using Types = FunctionObjectCatalogue<Dim>;
    for (const auto& name : functions.keys()) {
        const auto d = functions.subDict(name);
        const auto type = d.template get<std::string>("type");
        if (!Types::contains(type)) {
            d.failWith("type", Types::unknownNameMessage("function object type", type));
        }
        Entry e;
        e.name = name;
        e.type = type;
        e.object =
            Types::template create<FunctionObject<Dim>>(type, Setup<Dim>{d, regions, physics_});
        e.interval = d.template getOr<double>("writeInterval", 0.0, core::positive<double>());
        e.lastIndex = e.interval > 0.0 ? intervalIndex(startTime, e.interval) : 0;
        entries_.push_back(std::move(e));
    }
}

void clearLaterOutput(const fs::path& dir, double startTime, bool restarted) {
    if (!restarted) {
        fs::remove_all(dir);
        return;
    }
    if (!fs::exists(dir)) {
        return;
    }
    for (const auto& sub : fs::directory_iterator(dir)) {
        double t = 0.0;
        try {
            t = std::stod(sub.path().filename().string());
        } catch (const std::exception&) {
            continue; // not a start-time directory
        }
        if (t >= startTime - 1e-12 * std::max(1.0, std::abs(startTime))) {
            fs::remove_all(sub.path());
            continue;
        }
        for (const auto& file : fs::directory_iterator(sub.path())) {
            if (file.path().extension() == ".dat") {
                trimAfter(file.path(), startTime);
            }
        }
    }
}

template <int Dim>
void FunctionObjects<Dim>::openFiles(Entry& e, const fs::path& out, bool append) {
    fs::create_directories(out);
    for (const auto& q : e.object->quantities()) {
        const fs::path path = out / (q.name + ".dat");
        std::ofstream f(path, append ? std::ios::app : std::ios::trunc);
        if (!append) {
            for (const auto& h : q.header) {
                f << "# " << h << "\n";
            }
            f << "# Time";
            for (const auto& c : q.columns) {
                f << " " << c;
            }
            f << "\n";
        }
        e.paths.push_back(path);
        e.files.push_back(std::move(f));
        failIfNotWritten(e, e.files.size() - 1);
    }
}

template <int Dim>
void FunctionObjects<Dim>::open(const fs::path& caseDir, double startTime, bool restarted) {
    for (auto& e : entries_) {
        const fs::path dir = caseDir / "postProcessing" / e.name;
        clearLaterOutput(dir, startTime, restarted);
        openFiles(e, dir / core::timeName(startTime), false);
    }
}

template <int Dim>
void FunctionObjects<Dim>::openForPostProcess(const std::string& name, const fs::path& caseDir,
                                              double firstTime, bool append) {
    std::string names;
    for (const auto& e : entries_) {
        names += (names.empty() ? "" : ", ") + e.name;
    }
    std::erase_if(entries_, [&](const Entry& e) { return e.name != name; });
    if (entries_.empty()) {
        functions_.failWith(
            "", "-func " + name + ": no function object of that name; " +
                    (names.empty() ? std::string("there are none") : "the case has: " + names));
    }
    const fs::path out = caseDir / "postProcessing" / name / core::timeName(firstTime);
    if (!append) {
        fs::remove_all(out);
    }
    openFiles(entries_.front(), out, append);
    entries_.front().evaluated = append; // its warnings came with the first time processed
}

template <int Dim>
FunctionObjects<Dim>::~FunctionObjects() = default;

template <int Dim>
void FunctionObjects<Dim>::warnOfMissingValues(const Entry& e,
                                               const std::vector<std::vector<double>>& rows,
                                               double t) {
    const auto quantities = e.object->quantities();
    std::string missing;
    for (std::size_t q = 0; q < rows.size() && q < quantities.size(); ++q) {
        std::string columns;
        for (std::size_t c = 0; c < rows[q].size() && c < quantities[q].columns.size(); ++c) {
            if (std::isnan(rows[q][c])) {
                columns += (columns.empty() ? "" : " ") + quantities[q].columns[c];
            }
        }
        if (!columns.empty()) {
            missing += (missing.empty() ? "" : "; ") + quantities[q].name + ": " + columns;
        }
    }
    if (!missing.empty()) {
        core::warning("function object '" + e.name + "' has no value at t = " + number(t) +
                      " s in columns (" + missing +
                      "): no fluid is near their points, which may lie outside the particles; "
                      "they read nan until fluid reaches them");
    }
}

template <int Dim>
void FunctionObjects<Dim>::failIfNotWritten(const Entry& e, std::size_t q) {
    if (!e.files[q]) {
        throw core::OutputError("cannot write " + e.paths[q].string() +
                                ": the disk is full or a file size limit was reached");
    }
}

template <int Dim>
bool FunctionObjects<Dim>::due(double t, bool force) const {
    return std::any_of(entries_.begin(), entries_.end(), [&](const Entry& e) {
        return force || e.interval <= 0.0 || intervalIndex(t, e.interval) > e.lastIndex;
    });
}

template <int Dim>
std::vector<std::pair<std::string, std::string>> FunctionObjects<Dim>::types() const {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& e : entries_) {
        out.emplace_back(e.name, e.type);
    }
    return out;
}

template <int Dim>
void FunctionObjects<Dim>::execute(double t, const particles::ParticleSet<Dim>& set, bool force) {
    bool searched = false;
    run(t, force, true, [&](const Entry& e) {
        if (!searched && e.object->needsSearch()) {
            search_.build(set.position);
            searched = true;
        }
        return e.object->evaluate(FieldContext<Dim>{set, search_, physics_, removedMass_});
    });
}

template <int Dim>
void FunctionObjects<Dim>::executeParallel(
    double t, bool force, const particles::ParticleSet<Dim>& gathered,
    const particles::ParticleSet<Dim>& local, std::size_t owned, bool writes,
    const std::function<void(std::vector<double>&)>& sumOverRanks) {
    bool searchedAll = false, searchedLocal = false;
    run(t, force, writes, [&](const Entry& e) {
        if (e.object->sumsOverParticles()) {
            // On every rank, over its own particles (their neighbours among its ghosts too).
            if (!searchedLocal) {
                localSearch_.build(local.position);
                searchedLocal = true;
            }
            auto rows = e.object->evaluate(
                FieldContext<Dim>{local, localSearch_, physics_, removedMass_, owned});
            for (auto& row : rows) {
                sumOverRanks(row);
            }
            return rows;
        }
        if (!writes) {
            return std::vector<std::vector<double>>{}; // rank 0 evaluates it
        }
        if (!searchedAll && e.object->needsSearch()) {
            search_.build(gathered.position);
            searchedAll = true;
        }
        return e.object->evaluate(FieldContext<Dim>{gathered, search_, physics_, removedMass_});
    });
}

template <int Dim>
template <class Evaluate>
void FunctionObjects<Dim>::run(double t, bool force, bool writes, Evaluate&& evaluate) {
    // A file that cannot be written stops the run, but only after every object due has been
    // evaluated: in a parallel run the others' evaluations are collective.
    std::optional<core::OutputError> failed;
    for (auto& e : entries_) {
        if (!force && e.interval > 0.0) {
            const long index = intervalIndex(t, e.interval);
            if (index <= e.lastIndex) {
                continue;
            }
            e.lastIndex = index;
        }
        const auto rows = evaluate(e);
        if (!writes) {
            continue;
        }
        if (!e.evaluated) {
            e.evaluated = true;
            warnOfMissingValues(e, rows, t);
        }
        for (std::size_t q = 0; q < rows.size() && q < e.files.size(); ++q) {
            std::string line = number(t);
            for (const double v : rows[q]) {
                line += " " + (std::isnan(v) ? std::string("nan") : number(v));
            }
            e.files[q] << line << "\n";
            e.files[q].flush();
            try {
                failIfNotWritten(e, q);
            } catch (const core::OutputError& error) {
                failed = failed ? failed : error;
            }
        }
    }
    if (failed) {
        throw *failed;
    }
}

template class FunctionObjects<2>;
template class FunctionObjects<3>;

} // namespace sluice::postprocessing
