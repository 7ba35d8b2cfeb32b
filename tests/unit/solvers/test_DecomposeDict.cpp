// SPDX-License-Identifier: Apache-2.0
// system/decomposeDict (solvers/common/ParallelParticles.hpp): the annotated defaults of
// etc/caseDicts/decomposeDict are the code's, no file means the defaults, and bad values are
// errors naming the file, the line and the key.
#include "core/InputError.hpp"
#include "solvers/common/ParallelParticles.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

using namespace sluice;
namespace fs = std::filesystem;

namespace {

fs::path caseWith(const std::string& text) {
    const fs::path dir =
        fs::temp_directory_path() / ("sluice_decompose_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    if (!text.empty()) {
        std::ofstream(dir / "system" / "decomposeDict") << text;
    }
    return dir;
}

std::string errorOf(const std::string& text) {
    try {
        solvers::DecomposeSettings::read(caseWith(text));
    } catch (const core::InputError& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST(DecomposeDict, TheAnnotatedDefaultsAreTheCodes) {
    const fs::path dir = caseWith("");
    fs::copy_file(fs::path(SLUICE_SOURCE_DIR) / "etc/caseDicts/decomposeDict",
                  dir / "system" / "decomposeDict");
    const auto annotated = solvers::DecomposeSettings::read(dir);
    const solvers::DecomposeSettings defaults;
    EXPECT_EQ(annotated.method, defaults.method);
    EXPECT_EQ(annotated.maxImbalance, defaults.maxImbalance);
    EXPECT_FALSE(annotated.subdomains); // commented out: runParallel's 2
    EXPECT_EQ(annotated.file, "system/decomposeDict");
    const auto none = solvers::DecomposeSettings::read(caseWith(""));
    EXPECT_EQ(none.method, "rcb");
    EXPECT_EQ(none.file, "");
    const auto chosen = solvers::DecomposeSettings::read(
        caseWith("method: hsfc\nmaxImbalance: 1.3\nnumberOfSubdomains: 4\n"));
    EXPECT_EQ(chosen.method, "hsfc");
    EXPECT_EQ(chosen.maxImbalance, 1.3);
    EXPECT_EQ(chosen.subdomains, 4);
}

TEST(DecomposeDict, BadValuesNameTheirKey) {
    const std::string method = errorOf("maxImbalance: 1.2\nmethod: scotch\n");
    EXPECT_NE(method.find("decomposeDict:2: key 'method'"), std::string::npos) << method;
    EXPECT_NE(method.find("rcb"), std::string::npos) << method;
    const std::string imbalance = errorOf("maxImbalance: 0.5\n");
    EXPECT_NE(imbalance.find("key 'maxImbalance': expected a number of at least 1, found '0.5'"),
              std::string::npos)
        << imbalance;
    const std::string count = errorOf("numberOfSubdomains: -2\n");
    EXPECT_NE(count.find("key 'numberOfSubdomains'"), std::string::npos) << count;
}
