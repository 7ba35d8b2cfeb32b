// SPDX-License-Identifier: Apache-2.0
#include "core/Dictionary.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using sluice::core::Dictionary;
using sluice::core::InputError;
namespace core = sluice::core;

namespace {

/// Runs f, expects an InputError, and returns it.
template <class F>
InputError expectInputError(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError was thrown";
    return InputError("", 0, "", "none");
}

const char* sphDict = R"(dimensions: 2
time:
  endTime: 1.5
  writeInterval: -0.1
  courantNumber: high
gravity: [0, -9.81]
gravity3: [0, 0, -9.81]
bad: .nan
kernel:
  type: wendlandC2
open: [xmax, ymax]
count: 2.5
)";

} // namespace

TEST(Dictionary, TypedLookupWithDefaults) {
    const auto d = Dictionary::fromString(sphDict, "system/sphDict");
    EXPECT_EQ(d.get<int>("dimensions"), 2);
    const auto time = d.subDict("time");
    EXPECT_DOUBLE_EQ(time.get<double>("endTime"), 1.5);
    EXPECT_DOUBLE_EQ(time.getOr<double>("maxDeltaT", 1e-3), 1e-3);
    EXPECT_EQ(d.subDict("kernel").getChoice("type", {"cubicSpline", "wendlandC2"}), "wendlandC2");
    EXPECT_EQ(d.subDictOrEmpty("viscosity").getOr<std::string>("model", "morris"), "morris");
    EXPECT_EQ(d.getStringList("open"), (std::vector<std::string>{"xmax", "ymax"}));
    EXPECT_TRUE(d.has("time"));
    EXPECT_FALSE(d.has("integrator"));
}

TEST(Dictionary, VectorsIn2DAnd3D) {
    const auto d = Dictionary::fromString(sphDict, "f");
    EXPECT_EQ(d.getVector("gravity", 2), Eigen::Vector3d(0, -9.81, 0));
    EXPECT_EQ(d.getVector("gravity3", 3), Eigen::Vector3d(0, 0, -9.81));
    // A 2-component vector in a 3D case, and a 3D vector with z != 0 in a 2D case, are errors.
    const auto e = expectInputError([&] { d.getVector("gravity", 3); });
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(std::string(e.what()).find("3D"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[0, -9.81]"), std::string::npos) << e.what();
    const auto e2 = expectInputError([&] { d.getVector("gravity3", 2); });
    EXPECT_EQ(e2.line(), 7);
}

TEST(Dictionary, ErrorsNameFileLineKeyExpectedAndFound) {
    const auto d = Dictionary::fromString(sphDict, "system/sphDict");
    const auto time = d.subDict("time");
    const auto e =
        expectInputError([&] { time.get<double>("writeInterval", core::positive<double>()); });
    EXPECT_STREQ(e.what(),
                 "system/sphDict:4: key 'time.writeInterval': expected a positive number, "
                 "found '-0.1'");
    const auto notNumber = expectInputError([&] { time.get<double>("courantNumber"); });
    EXPECT_EQ(notNumber.line(), 5);
    EXPECT_NE(std::string(notNumber.what()).find("found 'high'"), std::string::npos);
    const auto missing = expectInputError([&] { time.get<double>("maxDeltaT"); });
    EXPECT_EQ(missing.key(), "time.maxDeltaT");
    EXPECT_EQ(missing.line(), 2); // the line of "time:", the dictionary that lacks the key
    EXPECT_NE(std::string(missing.what()).find("missing"), std::string::npos);
    const auto nan = expectInputError([&] { d.get<double>("bad"); });
    EXPECT_NE(std::string(nan.what()).find("finite"), std::string::npos) << nan.what();
    const auto notInt = expectInputError([&] { d.get<int>("count"); });
    EXPECT_NE(std::string(notInt.what()).find("an integer"), std::string::npos) << notInt.what();
    const auto notDict = expectInputError([&] { d.subDict("dimensions"); });
    EXPECT_NE(std::string(notDict.what()).find("dictionary"), std::string::npos);
}

TEST(Dictionary, UnknownChoiceListsValidNamesAndSuggests) {
    const auto d = Dictionary::fromString("type: wendlandc2\n", "f");
    const auto e = expectInputError([&] {
        d.getChoice("type", {"cubicSpline", "wendlandC2", "quinticSpline"});
    });
    const std::string what = e.what();
    EXPECT_NE(what.find("cubicSpline, wendlandC2, quinticSpline"), std::string::npos) << what;
    EXPECT_NE(what.find("did you mean 'wendlandC2'"), std::string::npos) << what;
}

TEST(Dictionary, UnknownKeysWarnWithSuggestion) {
    const auto d =
        Dictionary::fromString("endTim: 1\nwriteInterval: 0.1\nzzz: 3\n", "system/sphDict");
    const auto w = d.subDictOrEmpty("x").unknownKeyWarnings({});
    EXPECT_TRUE(w.empty());
    const auto warnings = d.unknownKeyWarnings({"endTime", "writeInterval"});
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(warnings[0],
              "system/sphDict:1: unknown key 'endTim' is ignored (did you mean 'endTime'?)");
    EXPECT_EQ(warnings[1], "system/sphDict:3: unknown key 'zzz' is ignored");
}

TEST(Dictionary, SyntaxErrorsAndFilesNameTheLine) {
    const auto e =
        expectInputError([] { Dictionary::fromString("a: 1\nb: [1, 2\nc: 3\n", "sphDict"); });
    EXPECT_GE(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos);
    const auto dup =
        expectInputError([] { Dictionary::fromString("a: 1\nb: 2\na: 3\n", "sphDict"); });
    EXPECT_EQ(dup.line(), 3);
    const auto list = expectInputError([] { Dictionary::fromString("- 1\n- 2\n", "sphDict"); });
    EXPECT_NE(std::string(list.what()).find("dictionary"), std::string::npos);
    const auto none = expectInputError([] { Dictionary::fromFile("/nonexistent/sphDict"); });
    EXPECT_NE(std::string(none.what()).find("does not exist"), std::string::npos);

    const auto file = std::filesystem::temp_directory_path() / "sluice_test_dict.yaml";
    std::ofstream(file) << "dimensions: 3\nparticleSpacing: 0\n";
    const auto d = Dictionary::fromFile(file);
    const auto zero =
        expectInputError([&] { d.get<double>("particleSpacing", core::positive<double>()); });
    EXPECT_EQ(zero.file(), file.string());
    EXPECT_EQ(zero.line(), 2);
    std::filesystem::remove(file);
}

TEST(Dictionary, ListsOfDictionariesKeepTheirPaths) {
    const auto d = Dictionary::fromString("regions:\n  - name: a\n  - name: b\n    kind: 3\n", "p");
    const auto regions = d.dictList("regions");
    ASSERT_EQ(regions.size(), 2u);
    EXPECT_EQ(regions[1].path(), "regions[1]");
    const auto e = expectInputError([&] { regions[1].get<std::string>("shape"); });
    EXPECT_EQ(e.key(), "regions[1].shape");
    EXPECT_EQ(e.line(), 3);
}
