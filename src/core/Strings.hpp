// SPDX-License-Identifier: Apache-2.0
#pragma once
// Small string helpers shared by the dictionary and the registries.

#include <string>
#include <string_view>
#include <vector>

namespace sluice::core {

/// Optimal-string-alignment edit distance (Levenshtein plus transpositions), case-insensitive.
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word`, or "" when none is close enough to be a plausible typo.
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

/// A number as a person writes it: at most 6 significant digits, no trailing zeros.
std::string formatNumber(double value);

/// "a, b, c"
std::string joinNames(const std::vector<std::string>& names);

} // namespace sluice::core
