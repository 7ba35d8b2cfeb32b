// SPDX-License-Identifier: Apache-2.0
#include "Time.hpp"

#include "Strings.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace sluice::core {

std::string timeName(double t) {
    return formatNumber(t);
}

std::filesystem::path particleFile(const std::filesystem::path& timeDir) {
    const auto serial = timeDir / "particles.vtp";
    const auto parallel = timeDir / "particles.pvtp";
    return !std::filesystem::exists(serial) && std::filesystem::exists(parallel) ? parallel
                                                                                 : serial;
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
        if (!std::filesystem::exists(particleFile(entry.path()))) {
            continue;
        }
        out.push_back({name, value, entry.path()});
    }
    std::sort(out.begin(), out.end(),
              [](const TimeDirectory& a, const TimeDirectory& b) { return a.value < b.value; });
    return out;
}

std::vector<TimeDirectory> selectTimes(const std::vector<TimeDirectory>& all,
                                       const std::string& ranges, bool latestOnly) {
    struct Range {
        double low, high;
    };
    std::vector<Range> wanted;
    const auto bad = [&](const std::string& item) {
        return std::invalid_argument("-time '" + ranges + "': cannot read '" + item +
                                     "'; expected times and ranges such as 0.1, 0.2:0.5, :0.3 "
                                     "or 0.4:, separated by commas");
    };
    const auto number = [&](const std::string& text, const std::string& item, double empty) {
        if (text.empty()) {
            return empty;
        }
        std::size_t used = 0;
        double v = 0.0;
        try {
            v = std::stod(text, &used);
        } catch (const std::exception&) {
            throw bad(item);
        }
        if (used != text.size() || !std::isfinite(v)) {
            throw bad(item);
        }
        return v;
    };
    std::size_t begin = 0;
    while (!ranges.empty() && begin <= ranges.size()) {
        const std::size_t end = std::min(ranges.find(',', begin), ranges.size());
        const std::string item = ranges.substr(begin, end - begin);
        const auto colon = item.find(':');
        if (item.empty() || item == ":" || item.find(':', colon + 1) != std::string::npos) {
            throw bad(item);
        }
        if (colon == std::string::npos) {
            const double t = number(item, item, 0.0);
            wanted.push_back({t, t});
        } else {
            wanted.push_back({number(item.substr(0, colon), item, -HUGE_VAL),
                              number(item.substr(colon + 1), item, HUGE_VAL)});
        }
        begin = end + 1;
    }
    std::vector<TimeDirectory> out;
    for (const auto& t : all) {
        const double tolerance = 1e-9 * std::max(1.0, std::abs(t.value));
        const bool in = wanted.empty() || std::any_of(wanted.begin(), wanted.end(), [&](auto r) {
                            return t.value >= r.low - tolerance && t.value <= r.high + tolerance;
                        });
        if (in) {
            out.push_back(t);
        }
    }
    if (latestOnly && out.size() > 1) {
        out.erase(out.begin(), out.end() - 1);
    }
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
