// SPDX-License-Identifier: Apache-2.0
#pragma once
// Time directories and write times, as OpenFOAM names and finds them.
//
// A time directory is named by its time with at most 6 significant digits and no trailing zeros
// ("0", "0.05", "0.1", "1.25"). Write times are startTime + k * writeInterval, computed from k
// (never by accumulating the interval), so the 20th write of 0.05 is exactly named "1".

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sluice::core {

/// The directory name of time `t`.
std::string timeName(double t);

/// A time directory found in a case: its name and the time it stands for.
struct TimeDirectory {
    std::string name;
    double value = 0.0;
    std::filesystem::path path;
};

/// The particle file of a time directory: particles.vtp, or a parallel run's particles.pvtp
/// (with its pieces) where only that exists.
std::filesystem::path particleFile(const std::filesystem::path& timeDir);

/// Every directory of `caseDir` whose name is a number and which holds `particles.vtp` (or
/// particles.pvtp),
/// in increasing time. Hidden (temporary) directories are ignored.
std::vector<TimeDirectory> timeDirectories(const std::filesystem::path& caseDir);

/// The newest time directory, if any.
std::optional<TimeDirectory> latestTime(const std::filesystem::path& caseDir);

/// The time directories of `all` that OpenFOAM's -time and -latestTime select: `ranges` is a
/// comma-separated list of times and ranges ("0.1", "0.2:0.5", ":0.3", "0.4:", bounds
/// included), empty for every time; `latestOnly` keeps the newest of those. A time matches a
/// directory within 1e-9 of it (relative above 1 s). std::invalid_argument names a malformed list.
std::vector<TimeDirectory> selectTimes(const std::vector<TimeDirectory>& all,
                                       const std::string& ranges, bool latestOnly);

/// When to write: startTime + k * writeInterval for k = 1, 2, ... and always endTime.
class WriteSchedule {
public:
    WriteSchedule(double startTime, double endTime, double writeInterval);

    /// The first write time strictly after `t` (endTime at most).
    double nextWriteTime(double t) const;
    /// Whether `t` is a write time, to within a relative 1e-9 of the interval.
    bool isWriteTime(double t) const;
    /// All write times after startTime up to endTime.
    std::vector<double> writeTimes() const;

    double startTime() const { return start_; }
    double endTime() const { return end_; }
    double writeInterval() const { return interval_; }

private:
    double start_;
    double end_;
    double interval_;
};

} // namespace sluice::core
