// SPDX-License-Identifier: Apache-2.0
#include "core/Time.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace sluice::core;

TEST(Time, DirectoryNamesHaveSixSignificantDigitsAndNoTrailingZeros) {
    EXPECT_EQ(timeName(0.0), "0");
    EXPECT_EQ(timeName(-0.0), "0");
    EXPECT_EQ(timeName(0.05), "0.05");
    EXPECT_EQ(timeName(0.1), "0.1");
    EXPECT_EQ(timeName(1.25), "1.25");
    EXPECT_EQ(timeName(2.0), "2");
    EXPECT_EQ(timeName(0.1 + 0.2), "0.3");
    EXPECT_EQ(timeName(1.0 / 3.0), "0.333333");
    EXPECT_EQ(timeName(123456.7), "123457");
}

TEST(Time, WriteTimesAreMultiplesOfTheIntervalNotSums) {
    const WriteSchedule s(0.0, 1.0, 0.05);
    const auto times = s.writeTimes();
    ASSERT_EQ(times.size(), 20u);
    EXPECT_EQ(timeName(times[19]), "1");
    EXPECT_DOUBLE_EQ(times[2], 3 * 0.05);
    for (std::size_t k = 0; k < times.size(); ++k) {
        EXPECT_EQ(timeName(times[k]), timeName((k + 1) * 0.05));
        EXPECT_TRUE(s.isWriteTime(times[k]));
    }
    EXPECT_FALSE(s.isWriteTime(0.07));
    EXPECT_DOUBLE_EQ(s.nextWriteTime(0.0), 0.05);
    EXPECT_DOUBLE_EQ(s.nextWriteTime(0.05), 0.1);
    EXPECT_DOUBLE_EQ(s.nextWriteTime(0.0999), 0.1);
    // A time that reached 0.1 up to round-off is at 0.1: the next write is 0.15, not 0.1 again.
    EXPECT_DOUBLE_EQ(s.nextWriteTime(0.1 - 1e-15), 0.15);
    EXPECT_DOUBLE_EQ(s.nextWriteTime(0.99), 1.0);
    // An end time that is not a multiple is still written.
    const WriteSchedule odd(0.2, 0.33, 0.05);
    const auto t = odd.writeTimes();
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(timeName(t[0]), "0.25");
    EXPECT_EQ(timeName(t[2]), "0.33");
}

TEST(Time, FindsTheLatestTimeDirectory) {
    const auto dir = std::filesystem::temp_directory_path() / "sluice_test_times";
    std::filesystem::remove_all(dir);
    for (const char* name : {"0", "0.05", "0.1", "1e-05", "constant", ".0.2.tmp", "0.15"}) {
        std::filesystem::create_directories(dir / name);
        std::ofstream(dir / name / "particles.vtp") << "x";
    }
    std::filesystem::create_directories(dir / "0.3"); // no particles.vtp: not a result
    const auto all = timeDirectories(dir);
    ASSERT_EQ(all.size(), 5u);
    EXPECT_EQ(all[0].name, "0");
    EXPECT_EQ(all[1].name, "1e-05");
    EXPECT_EQ(all[4].name, "0.15");
    const auto latest = latestTime(dir);
    ASSERT_TRUE(latest);
    EXPECT_EQ(latest->name, "0.15");
    EXPECT_DOUBLE_EQ(latest->value, 0.15);
    std::filesystem::remove_all(dir);
    EXPECT_FALSE(latestTime(dir));
}

// OpenFOAM's -time syntax (postProcess, listTimes): single times, closed and open ranges with
// their bounds included, lists of them, -latestTime of the selection; a malformed list is
// refused with what was expected.
TEST(SelectTimes, TimesAndRangesAsOpenFoamReadsThem) {
    std::vector<TimeDirectory> all;
    for (const double t : {0.0, 0.004, 0.008, 0.012, 0.016, 1.0}) {
        all.push_back({timeName(t), t, timeName(t)});
    }
    const auto names = [&](const std::string& ranges, bool latest = false) {
        std::string s;
        for (const auto& t : selectTimes(all, ranges, latest)) {
            s += (s.empty() ? "" : " ") + t.name;
        }
        return s;
    };
    EXPECT_EQ(names(""), "0 0.004 0.008 0.012 0.016 1");
    EXPECT_EQ(names("0.008"), "0.008");
    EXPECT_EQ(names("0.008:0.012"), "0.008 0.012");
    EXPECT_EQ(names(":0.004"), "0 0.004");
    EXPECT_EQ(names("0.012:"), "0.012 0.016 1");
    EXPECT_EQ(names("0,0.01:0.013,1"), "0 0.012 1");
    EXPECT_EQ(names("0.0080000000001"), "0.008"); // within 1e-9
    EXPECT_EQ(names("0.0081"), "");
    EXPECT_EQ(names("", true), "1");
    EXPECT_EQ(names(":0.01", true), "0.008");
    for (const std::string bad : {"x", "0.1:x", ":", "1:2:3", "0.1,", ",0.1", "0.1;0.2", "nan"}) {
        try {
            selectTimes(all, bad, false);
            ADD_FAILURE() << "'" << bad << "' was read";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("expected times and ranges such as"),
                      std::string::npos)
                << e.what();
        }
    }
}
