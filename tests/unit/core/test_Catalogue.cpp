// SPDX-License-Identifier: Apache-2.0
// core::Catalogue: one list of model types gives the names, the dispatch from a name to a type,
// run-time creation through a base class, the unknown-name message with a did-you-mean, and the
// warnings for keys of another model of the family.

#include "core/Catalogue.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

using namespace sluice;

namespace {

struct Base {
    virtual ~Base() = default;
    virtual double value() const = 0;
};
struct Morris final : Base {
    static constexpr const char* name = "morris";
    static std::vector<std::string> keys() { return {"latticeCorrection"}; }
    explicit Morris(double f)
        : f_(f) {}
    double value() const override { return f_; }
    double f_;
};
struct Cleary final : Base {
    static constexpr const char* name = "cleary";
    static std::vector<std::string> keys() { return {"clearyFactor"}; }
    explicit Cleary(double f)
        : f_(f) {}
    double value() const override { return 2 * f_; }
    double f_;
};
using Models = core::Catalogue<Morris, Cleary>;

} // namespace

TEST(Catalogue, NamesAreTheListsInItsOrder) {
    EXPECT_EQ(Models::names(), (std::vector<std::string>{"morris", "cleary"}));
    EXPECT_TRUE(Models::contains("cleary"));
    EXPECT_FALSE(Models::contains("moris"));
}

TEST(Catalogue, VisitGivesTheNamedType) {
    const auto twice = Models::visit("cleary", []<class M>() { return M(1.5).value(); });
    EXPECT_DOUBLE_EQ(twice, 3.0);
    EXPECT_THROW(Models::visit("moris", []<class M>() { return 0; }), core::UnknownNameError);
}

TEST(Catalogue, CreatesThroughTheBaseClass) {
    EXPECT_DOUBLE_EQ(Models::create<Base>("morris", 3.0)->value(), 3.0);
    EXPECT_DOUBLE_EQ(Models::create<Base>("cleary", 3.0)->value(), 6.0);
}

TEST(Catalogue, UnknownNameMessageSuggests) {
    EXPECT_EQ(Models::unknownNameMessage("viscosity model", "moris"),
              "unknown viscosity model 'moris'; valid viscosity models: morris, cleary (did you "
              "mean 'morris'?)");
}

TEST(Catalogue, KeysOfAnotherModelAreNamedInTheWarning) {
    const auto dict = core::Dictionary::fromString(
        "model: morris\nclearyFactor: 5\nlatticeCorrection: true\nlatticeCorection: true\n",
        "sphDict");
    testing::internal::CaptureStderr();
    Models::warnUnusedKeys<Morris>(dict, {"model"});
    const std::string warnings = testing::internal::GetCapturedStderr();
    EXPECT_NE(warnings.find("sphDict:2: key 'clearyFactor' is ignored: morris does not use it (it "
                            "is read by cleary)"),
              std::string::npos)
        << warnings;
    EXPECT_NE(warnings.find("sphDict:4: unknown key 'latticeCorection' is ignored (did you mean "
                            "'latticeCorrection'?)"),
              std::string::npos)
        << warnings;
    EXPECT_EQ(warnings.find("'latticeCorrection' is"), std::string::npos) << warnings;
    EXPECT_EQ(warnings.find("'model'"), std::string::npos) << warnings;
}
