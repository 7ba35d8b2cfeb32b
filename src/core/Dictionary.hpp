// SPDX-License-Identifier: Apache-2.0
#pragma once
// Dictionary: typed, checked access to one YAML mapping of a case file (yaml-cpp underneath).
//
// Every error is an InputError naming the file, the line, the dotted key, what was expected and
// what was found, e.g.
//   system/sphDict:14: key 'time.endTime': expected a positive number, found '-1'
// Unknown keys are not errors: warnUnknownKeys() reports them with a did-you-mean suggestion.
//
// Example:
//   auto sphDict = core::Dictionary::fromFile("system/sphDict");
//   const int dim = sphDict.get<int>("dimensions", core::oneOf<int>({2, 3}));
//   const auto time = sphDict.subDict("time");
//   const double endTime = time.get<double>("endTime", core::positive<double>());
//   const double interval = time.getOr<double>("writeInterval", 0.05, core::positive<double>());
//   const Eigen::Vector3d g = fluid.getVectorOr("gravity", dim, {0, -9.81, 0});

#include "InputError.hpp"
#include "Strings.hpp"

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace sluice::core {

/// A condition on a value, with the words that describe it in an error ("a positive number").
template <class T>
struct Constraint {
    std::function<bool(const T&)> holds;
    std::string expected;
};

template <class T>
Constraint<T> positive() {
    return {[](const T& v) { return v > T(0); },
            std::is_integral_v<T> ? "a positive integer" : "a positive number"};
}
template <class T>
Constraint<T> nonNegative() {
    return {[](const T& v) { return v >= T(0); }, "a number that is not negative"};
}
/// lo < v <= hi
inline Constraint<double> inHalfOpenRange(double lo, double hi) {
    return {[lo, hi](const double& v) { return v > lo && v <= hi; },
            "a number in (" + formatNumber(lo) + ", " + formatNumber(hi) + "]"};
}
/// lo <= v < hi
inline Constraint<double> inRightOpenRange(double lo, double hi) {
    return {[lo, hi](const double& v) { return v >= lo && v < hi; },
            "a number in [" + formatNumber(lo) + ", " + formatNumber(hi) + ")"};
}
/// lo <= v <= hi
inline Constraint<double> inClosedRange(double lo, double hi) {
    return {[lo, hi](const double& v) { return v >= lo && v <= hi; },
            "a number in [" + formatNumber(lo) + ", " + formatNumber(hi) + "]"};
}
/// lo < v < hi
inline Constraint<double> inOpenRange(double lo, double hi) {
    return {[lo, hi](const double& v) { return v > lo && v < hi; },
            "a number in (" + formatNumber(lo) + ", " + formatNumber(hi) + ")"};
}
template <class T>
Constraint<T> oneOf(std::vector<T> values) {
    std::string words = "one of";
    for (std::size_t i = 0; i < values.size(); ++i) {
        words += (i ? ", " : " ") + std::to_string(values[i]);
    }
    return {[values](const T& v) {
                for (const auto& x : values) {
                    if (x == v) {
                        return true;
                    }
                }
                return false;
            },
            words};
}

class Dictionary {
public:
    /// The largest dictionary file fromFile reads [bytes].
    static constexpr std::uintmax_t maxDictionaryBytes = 64u * 1024u * 1024u;
    /// Reads a YAML file; a missing file, one larger than maxDictionaryBytes, a syntax error
    /// or a top level that is not a mapping is an InputError.
    static Dictionary fromFile(const std::filesystem::path& file);
    /// Parses YAML text as if it came from `fileName` (tests, generated input).
    static Dictionary fromString(const std::string& text, const std::string& fileName);

    const std::string& file() const { return file_; }
    /// Dotted path of this dictionary inside its file ("" at the top, "time", "regions[2]").
    const std::string& path() const { return path_; }
    /// 1-based line of this dictionary, or of `key` inside it when present.
    int line(const std::string& key = "") const;
    /// Dotted path of `key` inside this dictionary ("time.endTime").
    std::string keyPath(const std::string& key) const;

    bool has(const std::string& key) const;
    std::vector<std::string> keys() const;

    /// Required value of type T (double, int, long, bool, std::string).
    template <class T>
    T get(const std::string& key, const Constraint<T>& constraint = {}) const;
    /// Value of type T, or `fallback` when the key is absent. The fallback is not checked.
    template <class T>
    T getOr(const std::string& key, const T& fallback, const Constraint<T>& constraint = {}) const;

    /// A name from `choices`; an unknown one lists the valid names.
    std::string getChoice(const std::string& key, const std::vector<std::string>& choices) const;
    std::string getChoiceOr(const std::string& key, const std::vector<std::string>& choices,
                            const std::string& fallback) const;

    /// A vector for a case of `dimensions` (2 or 3): 2D takes 2 components, or 3 with the third
    /// 0; 3D takes exactly 3. Returned with 3 components (z = 0 in 2D).
    Eigen::Vector3d getVector(const std::string& key, int dimensions) const;
    Eigen::Vector3d getVectorOr(const std::string& key, int dimensions,
                                const Eigen::Vector3d& fallback) const;
    /// A list of such vectors, e.g. `points: [[0.2, 0.1], [0.3, 0.1]]`.
    std::vector<Eigen::Vector3d> getVectorList(const std::string& key, int dimensions) const;

    /// A list of scalars, e.g. `open: [ymax, xmax]`.
    std::vector<std::string> getStringList(const std::string& key) const;
    std::vector<std::string> getStringListOr(const std::string& key,
                                             const std::vector<std::string>& fallback) const;

    /// A required nested mapping.
    Dictionary subDict(const std::string& key) const;
    /// A nested mapping, or an empty one (so every lookup takes its default) when absent.
    Dictionary subDictOrEmpty(const std::string& key) const;
    /// A list of mappings, e.g. `regions:`.
    std::vector<Dictionary> dictList(const std::string& key) const;

    /// Warnings for keys not in `known`, each with a did-you-mean suggestion where one is close.
    std::vector<std::string> unknownKeyWarnings(const std::vector<std::string>& known) const;
    /// Prints unknownKeyWarnings() through core::warning.
    void warnUnknownKeys(const std::vector<std::string>& known) const;

    /// Throws the InputError for `key` with "expected <expected>, found <what was there>".
    [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
    /// Throws an InputError for `key` with a free-form message.
    [[noreturn]] void failWith(const std::string& key, const std::string& message) const;

    /// How the value at `key` reads in a message: 'text', [a, b], a dictionary, or 'missing'.
    std::string found(const std::string& key) const;

private:
    Dictionary(YAML::Node node, std::string file, std::string path, int ownLine = 0);
    YAML::Node required(const std::string& key) const;
    /// `value` as a vector of a `dimensions` case; fails at `key` when it is not one.
    Eigen::Vector3d toVector(const YAML::Node& value, const std::string& key, int dimensions,
                             const std::string& what) const;
    void checkDuplicateKeys() const;

    YAML::Node node_;
    std::string file_;
    std::string path_;
    int ownLine_ = 0; ///< line of this dictionary's key in its parent (0: use the node's mark)
};

} // namespace sluice::core
