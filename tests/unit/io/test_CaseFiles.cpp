// SPDX-License-Identifier: Apache-2.0
#include "core/InputError.hpp"
#include "integration/Integrators.hpp"
#include "io/FluidProperties.hpp"
#include "io/SphDict.hpp"
#include "kernels/Kernels.hpp"
#include "models/corrections/DensityDiffusion.hpp"
#include "models/corrections/ParticleShifting.hpp"
#include "models/eos/EquationsOfState.hpp"
#include "models/viscosity/ViscosityModels.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

using namespace sluice;
namespace fs = std::filesystem;

namespace {
fs::path writeFile(const std::string& name, const std::string& text) {
    const fs::path file =
        fs::temp_directory_path() / ("sluice_test_" + name + "_" + std::to_string(::getpid()));
    std::ofstream(file) << text;
    return file;
}

std::string errorOf(const fs::path& file, bool sph) {
    try {
        if (sph) {
            io::readSphDict(file);
        } else {
            io::readFluidProperties(file, 2);
        }
    } catch (const core::InputError& e) {
        return e.what();
    }
    return "no error";
}
} // namespace

TEST(FluidProperties, ReadsDefaultsAndViscosityEitherWay) {
    const auto f = writeFile("fp1", "density: 998\nkinematicViscosity: 1.0e-6\n");
    const auto fluid = io::readFluidProperties(f, 2);
    EXPECT_DOUBLE_EQ(fluid.density, 998);
    EXPECT_DOUBLE_EQ(fluid.kinematicViscosity, 1e-6);
    EXPECT_FALSE(fluid.soundSpeed);
    EXPECT_EQ(fluid.gravity, Eigen::Vector3d(0, -9.81, 0));
    const auto g = writeFile(
        "fp2", "density: 1000\ndynamicViscosity: 2.0e-3\nsoundSpeed: 40\ngravity: [0, 0, -9.81]\n");
    const auto fluid3 = io::readFluidProperties(g, 3);
    EXPECT_DOUBLE_EQ(fluid3.kinematicViscosity, 2e-6);
    EXPECT_DOUBLE_EQ(*fluid3.soundSpeed, 40);
    EXPECT_NE(errorOf(g, false).find("2D vector"), std::string::npos); // read as 2D
    const auto both =
        writeFile("fp3", "density: 1000\ndynamicViscosity: 1e-3\nkinematicViscosity: 1e-6\n");
    EXPECT_NE(errorOf(both, false).find("not both"), std::string::npos);
    const auto negative = writeFile("fp4", "density: 1000\nkinematicViscosity: -1e-6\n");
    EXPECT_NE(errorOf(negative, false).find(":2: key 'kinematicViscosity'"), std::string::npos);
    fs::remove(f);
    fs::remove(g);
    fs::remove(both);
    fs::remove(negative);
}

// Neither viscosity key: the case runs with water's dynamic viscosity and a warning that names
// the file and the value used (it ran silently before; issue 19, item 4). One key: no warning.
TEST(FluidProperties, NoViscosityKeyWarnsThatWatersIsUsed) {
    const auto none = writeFile("fp5", "density: 998\n");
    testing::internal::CaptureStderr();
    const auto fluid = io::readFluidProperties(none, 2);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_DOUBLE_EQ(fluid.kinematicViscosity, 1e-3 / 998);
    EXPECT_NE(err.find("neither dynamicViscosity nor kinematicViscosity"), std::string::npos)
        << err;
    EXPECT_NE(err.find(none.string()), std::string::npos) << err;
    EXPECT_NE(err.find("1e-3 Pa s"), std::string::npos) << err;
    const auto one = writeFile("fp6", "density: 998\nkinematicViscosity: 1.0e-6\n");
    testing::internal::CaptureStderr();
    io::readFluidProperties(one, 2);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    fs::remove(none);
    fs::remove(one);
}

TEST(FluidProperties, AutoSoundSpeedFollowsTheCaseFormula) {
    io::FluidProperties fluid;
    const auto c = io::autoSoundSpeed(fluid, 2.0, 0.0);
    EXPECT_NEAR(c.value, 10.0 * std::sqrt(2.0 * 9.81 * 2.0), 1e-12);
    EXPECT_NE(c.reason.find("sqrt(2 |g| H)"), std::string::npos);
    EXPECT_NEAR(io::autoSoundSpeed(fluid, 0.01, 5.0).value, 50.0, 1e-12);
    fluid.gravity.setZero();
    EXPECT_THROW(io::autoSoundSpeed(fluid, 1.0, 0.0), core::InputError);
}

TEST(SphDict, DefaultsAndChecks) {
    const auto f = writeFile("sph1", "dimensions: 2\ntime:\n  endTime: 0.5\n");
    const auto s = io::readSphDict(f);
    EXPECT_EQ(s.solver, "wcsph");
    EXPECT_EQ(s.kernel.type, "wendlandC2");
    EXPECT_DOUBLE_EQ(s.kernel.smoothingLengthRatio, 1.39);
    EXPECT_TRUE(s.kernel.latticeCorrection);
    EXPECT_DOUBLE_EQ(s.pressureSolver.warmStart, 0.5);
    EXPECT_FALSE(s.pressureSolver.relaxation); // auto
    EXPECT_DOUBLE_EQ(s.time.endTime, 0.5);
    EXPECT_DOUBLE_EQ(s.time.courantNumber, 0.25);
    EXPECT_FALSE(s.time.fixedDeltaT);
    EXPECT_EQ(s.integrator.type, "leapfrog");

    const std::vector<std::pair<std::string, std::string>> bad{
        {"dimensions: 4\ntime: {endTime: 1}\n", ":1: key 'dimensions': expected one of 2, 3"},
        {"dimensions: 2\n", "key 'time'"},
        {"dimensions: 2\ntime: {endTime: 1, courantNumber: 1.5}\n", "time.courantNumber"},
        {"dimensions: 2\ntime: {endTime: 1}\nkernel: {type: gauss}\n",
         "cubicSpline, wendlandC2, quinticSpline"},
        {"dimensions: 2\ntime: {endTime: 1}\npressureSolver: {minIterations: 5, maxIterations: "
         "3}\n",
         "must not exceed"},
        {"dimensions: 2\ntime: {endTime: 1}\ndomain: {min: [0, 0], max: [1, 0], periodic: [x]}\n",
         "below domain.max"},
        {"dimensions: 2\ntime: {endTime: 1}\ndomain: {min: [0, 0], max: [1, 1], periodic: [z]}\n",
         "among x, y"},
        {"dimensions: 2\ntime: {endTime: 1}\nviscosity: {minimumDistanceFactor: 1}\n", "in (0, 1)"},
        {"dimensions: 2\ntime: {endTime: 1, fixedDeltaT: -1}\n", "positive number or none"},
        {"dimensions: 2\ntime: {endTime: 1}\npressureSolver: {chebyshev: 1}\n",
         "key 'pressureSolver.chebyshev': expected a number in [0, 1), found '1'"},
    };
    for (std::size_t i = 0; i < bad.size(); ++i) {
        const auto file = writeFile("sphbad" + std::to_string(i), bad[i].first);
        const std::string what = errorOf(file, true);
        EXPECT_NE(what.find(bad[i].second), std::string::npos) << bad[i].first << " -> " << what;
        EXPECT_NE(what.find(file.string() + ":"), std::string::npos) << what;
        fs::remove(file);
    }
    fs::remove(f);
}

TEST(CaseDicts, AnnotatedDefaultsAreTheCodesDefaults) {
    const fs::path dir = SLUICE_SOURCE_DIR "/etc/caseDicts";
    const auto annotated = io::readSphDict(dir / "sphDict");
    const io::SphDict defaults;
    EXPECT_EQ(annotated.solver, defaults.solver);
    EXPECT_EQ(annotated.kernel.type, defaults.kernel.type);
    EXPECT_EQ(annotated.kernel.smoothingLengthRatio, defaults.kernel.smoothingLengthRatio);
    EXPECT_EQ(annotated.kernel.latticeCorrection, defaults.kernel.latticeCorrection);
    EXPECT_EQ(annotated.equationOfState.model, defaults.equationOfState.model);
    EXPECT_EQ(annotated.equationOfState.pressureDegree, defaults.equationOfState.pressureDegree);
    EXPECT_EQ(annotated.equationOfState.backgroundPressure,
              defaults.equationOfState.backgroundPressure);
    EXPECT_EQ(annotated.tensileCorrection.stabilityDegree,
              defaults.tensileCorrection.stabilityDegree);
    EXPECT_EQ(annotated.tensileCorrection.stabilityPositiveFactor,
              defaults.tensileCorrection.stabilityPositiveFactor);
    EXPECT_EQ(annotated.tensileCorrection.stabilityNegativeFactor,
              defaults.tensileCorrection.stabilityNegativeFactor);
    EXPECT_EQ(annotated.viscosity.model, defaults.viscosity.model);
    EXPECT_EQ(annotated.viscosity.minimumDistanceFactor, defaults.viscosity.minimumDistanceFactor);
    EXPECT_FALSE(annotated.section("viscosity").has("clearyFactor")); // commented: the default
    EXPECT_EQ(models::ClearyViscosity::defaultFactor(2), 4.963);
    EXPECT_EQ(models::ClearyViscosity::defaultFactor(3), 5.8);
    EXPECT_EQ(annotated.viscosity.solution, defaults.viscosity.solution);
    EXPECT_EQ(annotated.viscosity.implicitTolerance, defaults.viscosity.implicitTolerance);
    EXPECT_EQ(annotated.viscosity.implicitMaxIterations, defaults.viscosity.implicitMaxIterations);
    EXPECT_EQ(annotated.pressureSolver.relaxation, defaults.pressureSolver.relaxation);
    EXPECT_EQ(annotated.pressureSolver.maxDensityError, defaults.pressureSolver.maxDensityError);
    EXPECT_EQ(annotated.pressureSolver.minIterations, defaults.pressureSolver.minIterations);
    EXPECT_EQ(annotated.pressureSolver.maxIterations, defaults.pressureSolver.maxIterations);
    EXPECT_EQ(annotated.pressureSolver.warmStart, defaults.pressureSolver.warmStart);
    EXPECT_EQ(annotated.pressureSolver.chebyshev, defaults.pressureSolver.chebyshev);
    EXPECT_EQ(annotated.time.startFrom, defaults.time.startFrom);
    EXPECT_EQ(annotated.time.endTime, defaults.time.endTime);
    EXPECT_EQ(annotated.time.writeInterval, defaults.time.writeInterval);
    EXPECT_EQ(annotated.time.courantNumber, defaults.time.courantNumber);
    EXPECT_EQ(annotated.time.maxDeltaT, defaults.time.maxDeltaT);
    EXPECT_EQ(annotated.time.fixedDeltaT, defaults.time.fixedDeltaT);
    EXPECT_EQ(annotated.time.logInterval, defaults.time.logInterval);
    EXPECT_TRUE(annotated.section("time").has("logInterval"));
    EXPECT_EQ(annotated.integrator.type, defaults.integrator.type);
    EXPECT_EQ(annotated.integrator.arkodeMethod, defaults.integrator.arkodeMethod);
    EXPECT_EQ(annotated.integrator.arkodeAdaptive, defaults.integrator.arkodeAdaptive);
    EXPECT_EQ(annotated.integrator.relativeTolerance, defaults.integrator.relativeTolerance);
    EXPECT_EQ(annotated.integrator.absoluteTolerance, defaults.integrator.absoluteTolerance);
    EXPECT_EQ(annotated.densityDiffusion.model, defaults.densityDiffusion.model);
    EXPECT_EQ(annotated.densityDiffusion.delta, defaults.densityDiffusion.delta);

    const auto fluid = io::readFluidProperties(dir / "fluidProperties", 2);
    const io::FluidProperties fluidDefaults;
    EXPECT_EQ(fluid.density, fluidDefaults.density);
    EXPECT_EQ(fluid.kinematicViscosity, fluidDefaults.kinematicViscosity);
    EXPECT_EQ(fluid.soundSpeed, fluidDefaults.soundSpeed);
    EXPECT_EQ(fluid.gravity, fluidDefaults.gravity);
}

// etc/caseDicts/sphDict names every model of every catalogue and every key a model reads of its
// sub-dictionary (issue 18, item 6), as a value or in a comment: a model added to a catalogue
// with keys the annotated dictionary does not mention fails here.
TEST(CaseDicts, TheAnnotatedSphDictNamesEveryModelAndItsKeys) {
    std::ifstream in(SLUICE_SOURCE_DIR "/etc/caseDicts/sphDict");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_FALSE(text.empty());
    const auto mentions = [&](const std::string& word) {
        for (std::size_t at = text.find(word); at != std::string::npos;
             at = text.find(word, at + 1)) {
            const bool startsWord =
                at == 0 || !std::isalnum(static_cast<unsigned char>(text[at - 1]));
            const std::size_t end = at + word.size();
            const bool endsWord =
                end == text.size() || !std::isalnum(static_cast<unsigned char>(text[end]));
            if (startsWord && endsWord) {
                return true;
            }
        }
        return false;
    };
    const auto check = [&]<class Catalogue>(const std::string& family) {
        for (const auto& name : Catalogue::names()) {
            EXPECT_TRUE(mentions(name)) << family << " model '" << name << "'";
            const auto keys = Catalogue::visit(name, []<class M>() {
                if constexpr (requires { M::keys(); }) {
                    return M::keys();
                } else {
                    return std::vector<std::string>{};
                }
            });
            for (const auto& key : keys) {
                EXPECT_TRUE(mentions(key))
                    << family << " model '" << name << "' key '" << key << "'";
            }
        }
    };
    check.template operator()<models::ViscosityCatalogue>("viscosity");
    check.template operator()<models::ShiftingCatalogue>("particleShifting");
    check.template operator()<eos::EquationOfStateCatalogue>("equationOfState");
    check.template operator()<models::DiffusionCatalogue>("densityDiffusion");
    check.template operator()<integration::IntegratorCatalogue>("integrator");
    check.template operator()<kernels::KernelCatalogue<2>>("kernel");
}
