#include "core/Registry.hpp"

#include <gtest/gtest.h>

using sluice::core::Registry;
using sluice::core::UnknownNameError;

namespace {
struct Model {
    virtual ~Model() = default;
    virtual double value() const = 0;
};
struct Morris : Model {
    explicit Morris(double f)
        : f_(f) {}
    double value() const override { return f_; }
    double f_;
};
struct Cleary : Model {
    explicit Cleary(double f)
        : f_(f) {}
    double value() const override { return 2 * f_; }
    double f_;
};
} // namespace

TEST(Registry, CreatesByNameAndListsValidNames) {
    Registry<Model, double> models("viscosity model");
    models.add("morris", [](double f) { return std::make_unique<Morris>(f); });
    models.add("cleary", [](double f) { return std::make_unique<Cleary>(f); });
    EXPECT_DOUBLE_EQ(models.create("morris", 3.0)->value(), 3.0);
    EXPECT_DOUBLE_EQ(models.create("cleary", 3.0)->value(), 6.0);
    EXPECT_EQ(models.names(), (std::vector<std::string>{"cleary", "morris"}));
    try {
        models.create("moris", 1.0);
        FAIL() << "unknown name accepted";
    } catch (const UnknownNameError& e) {
        EXPECT_STREQ(e.what(), "unknown viscosity model 'moris'; valid viscosity models: cleary, "
                               "morris (did you mean 'morris'?)");
    }
    EXPECT_THROW(models.add("morris", nullptr), std::logic_error);
}
