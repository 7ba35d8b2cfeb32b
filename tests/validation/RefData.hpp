// SPDX-License-Identifier: Apache-2.0
#pragma once
// Reads a CSV of refdata/: '#' comment lines (the citation), one header row, comma-separated
// numbers; an empty field is NaN.

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sluice::validation {

inline std::map<std::string, std::vector<double>> readRefData(const std::string& name) {
    const std::string path = std::string(SLUICE_SOURCE_DIR) + "/refdata/" + name;
    std::ifstream in(path);
    if (!in) {
        throw std::runtime_error("cannot open " + path);
    }
    std::vector<std::string> header;
    std::map<std::string, std::vector<double>> columns;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') {
            continue;
        }
        std::vector<std::string> fields;
        std::stringstream s(line);
        std::string f;
        while (std::getline(s, f, ',')) {
            fields.push_back(f);
        }
        if (!line.empty() && line.back() == ',') {
            fields.emplace_back();
        }
        if (header.empty()) {
            header = fields;
            continue;
        }
        for (std::size_t i = 0; i < header.size(); ++i) {
            columns[header[i]].push_back(
                i < fields.size() && !fields[i].empty() ? std::stod(fields[i]) : std::nan(""));
        }
    }
    return columns;
}

/// Linear interpolation of (x, y) samples at xi (clamped at the ends).
inline double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xi) {
    if (xi <= x.front()) {
        return y.front();
    }
    for (std::size_t i = 1; i < x.size(); ++i) {
        if (xi <= x[i]) {
            const double w = (xi - x[i - 1]) / (x[i] - x[i - 1]);
            return (1.0 - w) * y[i - 1] + w * y[i];
        }
    }
    return y.back();
}

} // namespace sluice::validation
