// SPDX-License-Identifier: Apache-2.0
#include "Time.hpp"

#include "Strings.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace sluice::core {

std::string timeName(double t) {
    return formatNumber(t);
}

std::vector<TimeDirectory> timeDirectories(const std::filesystem::path& caseDir) {
    std::vector<TimeDirectory> out;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(caseDir, ec)) {
        if (!entry.is_directory()) {
            continue;
        }
        const std::string name = entry.path().filename().string();
        if (name.empty() || name.front() == '.') {
            continue;
        }
        double value = 0.0;
        const auto [end, err] = std::from_chars(name.data(), name.data() + name.size(), value);
        if (err != std::errc() || end != name.data() + name.size() || !std::isfinite(value)) {
            continue;
        }
        if (!std::filesystem::exists(entry.path() / "particles.vtp")) {
            continue;
        }
        out.push_back({name, value, entry.path()});
    }
    std::sort(out.begin(), out.end(),
              [](const TimeDirectory& a, const TimeDirectory& b) { return a.value < b.value; });
    return out;
}

std::optional<TimeDirectory> latestTime(const std::filesystem::path& caseDir) {
    auto all = timeDirectories(caseDir);
    if (all.empty()) {
        return std::nullopt;
    }
    return all.back();
}

WriteSchedule::WriteSchedule(double startTime, double endTime, double writeInterval)
    : start_(startTime)
    , end_(endTime)
    , interval_(writeInterval) {}

double WriteSchedule::nextWriteTime(double t) const {
    const double tolerance = 1e-9;
    const double k = std::floor((t - start_) / interval_ + tolerance) + 1.0;
    return std::min(start_ + k * interval_, end_);
}

bool WriteSchedule::isWriteTime(double t) const {
    const double k = std::round((t - start_) / interval_);
    const bool onInterval = k >= 1.0 && std::abs(t - (start_ + k * interval_)) <= 1e-9 * interval_;
    const bool atEnd = std::abs(t - end_) <= 1e-9 * interval_;
    return onInterval || atEnd;
}

std::vector<double> WriteSchedule::writeTimes() const {
    std::vector<double> out;
    double t = start_;
    while (t < end_ - 1e-9 * interval_) {
        t = nextWriteTime(t);
        out.push_back(t);
    }
    return out;
}

} // namespace sluice::core
