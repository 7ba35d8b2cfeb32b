// The viscosity catalogue (models/viscosity/ViscosityModels.hpp): names, each model reading its
// own keys, warnings for keys the chosen model ignores.

#include "kernels/WendlandC2.hpp"
#include "models/viscosity/ViscosityModels.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace sluice;
using Vec2 = Eigen::Vector2d;

namespace {

models::ViscosityContext context() {
    models::ViscosityContext c;
    c.mu = 1.0e-3;
    c.nu = 1.0e-6;
    c.rho0 = 1000.0;
    c.dx = 0.01;
    c.eta2 = 0.01 * c.dx * c.dx;
    c.h = 0.013;
    c.soundSpeed = 20.0;
    return c;
}

models::ViscosityModel create(const std::string& yaml, std::string* warnings = nullptr) {
    const auto dict = core::Dictionary::fromString(yaml, "system/sphDict");
    const kernels::WendlandC2<2> W(0.013);
    testing::internal::CaptureStderr();
    auto model = models::createViscosity<2>(dict.subDictOrEmpty("viscosity"), context(), W);
    const std::string err = testing::internal::GetCapturedStderr();
    if (warnings) {
        *warnings = err;
    }
    return model;
}

std::string describe(const models::ViscosityModel& m) {
    return models::withViscosity(m, [](const auto& v) { return v.describe(); });
}

} // namespace

TEST(ViscosityCatalogue, NamesComeFromTheList) {
    EXPECT_EQ(models::ViscosityCatalogue::names(),
              (std::vector<std::string>{"morris", "cleary", "none"}));
}

TEST(ViscosityCatalogue, EachModelReadsItsOwnKeys) {
    const auto cleary = create("viscosity: {model: cleary, clearyFactor: 4.2}\n");
    ASSERT_TRUE(std::holds_alternative<models::ClearyViscosity>(cleary));
    EXPECT_NE(describe(cleary).find("clearyFactor 4.2"), std::string::npos) << describe(cleary);
    // The explicit step 0.125 h^2 / (nu 3 xi / (d + 2)) with h = 0.013, nu = 1e-6, xi = 4.2.
    const double limit = std::get<models::ClearyViscosity>(cleary).explicitStepLimit(0.013);
    EXPECT_NEAR(limit, 0.125 * 0.013 * 0.013 / (1e-6 * 3.0 * 4.2 / 4.0), 1e-12 * limit);

    const auto morris = create("viscosity: {model: morris}\n");
    ASSERT_TRUE(std::holds_alternative<models::MorrisViscosity>(morris));
    EXPECT_NEAR(std::get<models::MorrisViscosity>(morris).explicitStepLimit(0.013),
                0.125 * 0.013 * 0.013 / 1e-6, 1e-9);

    const auto none = create("viscosity: {model: none}\n");
    EXPECT_TRUE(std::holds_alternative<models::NoViscosity>(none));
    // morris is the default
    EXPECT_TRUE(std::holds_alternative<models::MorrisViscosity>(create("time: {endTime: 1}\n")));
}

TEST(ViscosityCatalogue, KeyOfAnotherModelIsAWarningNamingIt) {
    std::string warnings;
    create("viscosity:\n  model: cleary\n  latticeCorrection: true\n", &warnings);
    EXPECT_NE(warnings.find("system/sphDict:3: key 'viscosity.latticeCorrection' is ignored: "
                            "cleary does not use it (it is read by morris)"),
              std::string::npos)
        << warnings;
    create("viscosity:\n  model: morris\n  clearyFactr: 5\n", &warnings);
    EXPECT_NE(warnings.find("system/sphDict:3: unknown key 'viscosity.clearyFactr' is ignored "
                            "(did you mean 'clearyFactor'?)"),
              std::string::npos)
        << warnings;
    create("viscosity:\n  model: morris\n  latticeCorrection: true\n  solution: explicit\n",
           &warnings);
    EXPECT_EQ(warnings.find("ignored"), std::string::npos) << warnings;
}

TEST(ViscosityCatalogue, ClearyDefaultOutsideItsCalibrationWarns) {
    const auto dict = core::Dictionary::fromString("viscosity: {model: cleary}\n", "sphDict");
    auto c = context();
    testing::internal::CaptureStderr();
    models::createViscosity<2>(dict.subDict("viscosity"), c, kernels::WendlandC2<2>(0.013));
    EXPECT_EQ(testing::internal::GetCapturedStderr(), ""); // wendlandC2 at h/dx 1.3
    c.h = 0.02;
    testing::internal::CaptureStderr();
    models::createViscosity<2>(dict.subDict("viscosity"), c, kernels::WendlandC2<2>(0.02));
    EXPECT_NE(testing::internal::GetCapturedStderr().find("calibrated for wendlandC2 at "
                                                          "smoothingLengthRatio 1.3"),
              std::string::npos);
}
