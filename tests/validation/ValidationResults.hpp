// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a validation test measured, for doc/validation.md: each case writes
//
//   <results>/<case>/figures.csv   figure,value      (one row a figure: "wcsph.L/dx=50.keError")
//   <results>/<case>/<table>.csv   a header row, then numbers (curves for the plots)
//
// under $SLUICE_VALIDATION_RESULTS, or <build>/validation when it is not set.
// etc/validation/makeReport reads them, draws the plots and writes doc/validation.md.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace sluice::validation {

inline std::filesystem::path resultsDir(const std::string& caseName) {
    const char* env = std::getenv("SLUICE_VALIDATION_RESULTS");
    const std::filesystem::path dir =
        std::filesystem::path(env && *env ? env : SLUICE_RESULTS_DIR) / caseName;
    std::filesystem::create_directories(dir);
    return dir;
}

/// Sets one figure of a case (a later value of the same name replaces the earlier row). Tests
/// of one case that ctest -j runs side by side share its figures.csv: each holds an exclusive
/// lock on figures.csv.lock while it reads and rewrites the file, and the new file replaces the
/// old in one rename.
inline void recordFigure(const std::string& caseName, const std::string& figure, double value) {
    const auto file = resultsDir(caseName) / "figures.csv";
    const int lock = ::open((file.string() + ".lock").c_str(), O_CREAT | O_RDWR, 0644);
    if (lock < 0 || ::flock(lock, LOCK_EX) != 0) {
        throw std::runtime_error("cannot lock " + file.string() + ".lock");
    }
    std::vector<std::string> rows;
    {
        std::ifstream in(file);
        std::string line;
        while (std::getline(in, line)) {
            if (line.rfind(figure + ",", 0) != 0 && line != "figure,value") {
                rows.push_back(line);
            }
        }
    }
    char number[32];
    std::snprintf(number, sizeof number, "%.6g", value);
    rows.push_back(figure + "," + number);
    const auto staging = file.string() + "." + std::to_string(::getpid());
    {
        std::ofstream out(staging);
        out << "figure,value\n";
        for (const auto& r : rows) {
            out << r << "\n";
        }
    }
    std::filesystem::rename(staging, file);
    ::close(lock); // releases the lock
}

/// Writes a table (a curve) of a case: columns named in `header`, one row a vector of numbers.
inline void recordTable(const std::string& caseName, const std::string& table,
                        const std::vector<std::string>& header,
                        const std::vector<std::vector<double>>& rows) {
    std::ofstream out(resultsDir(caseName) / (table + ".csv"));
    for (std::size_t i = 0; i < header.size(); ++i) {
        out << (i ? "," : "") << header[i];
    }
    out << "\n";
    char number[32];
    for (const auto& row : rows) {
        for (std::size_t i = 0; i < row.size(); ++i) {
            std::snprintf(number, sizeof number, "%.9g", row[i]);
            out << (i ? "," : "") << number;
        }
        out << "\n";
    }
}

} // namespace sluice::validation
