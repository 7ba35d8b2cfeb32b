// SPDX-License-Identifier: Apache-2.0
#include "SphDict.hpp"

#include "core/Log.hpp"
#include "integration/ArkodeMethods.hpp"
#include "integration/Integrators.hpp"
#include "kernels/Kernels.hpp"
#include "models/corrections/DensityDiffusion.hpp"
#include "models/corrections/ParticleShifting.hpp"
#include "models/eos/EquationsOfState.hpp"
#include "models/viscosity/ViscosityModels.hpp"

namespace sluice::io {

using core::Dictionary;

int readDimensions(const Dictionary& dict) {
    return dict.get<int>("dimensions", core::oneOf<int>({2, 3}));
}

namespace {

DomainSettings readDomain(const Dictionary& d, int dim) {
    d.warnUnknownKeys({"min", "max", "periodic"});
    DomainSettings domain;
    domain.min = d.getVector("min", dim);
    domain.max = d.getVector("max", dim);
    for (int k = 0; k < dim; ++k) {
        if (!(domain.min[k] < domain.max[k])) {
            d.failWith("max", "domain.min must be below domain.max in every direction; found min " +
                                  d.found("min") + " and max " + d.found("max"));
        }
    }
    const std::vector<std::string> axes =
        dim == 2 ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"};
    for (const auto& axis : d.getStringListOr("periodic", {})) {
        bool found = false;
        for (int k = 0; k < dim; ++k) {
            if (axis == axes[k]) {
                domain.periodic[k] = true;
                found = true;
            }
        }
        if (!found) {
            d.failWith("periodic", "expected a list of axes among " + core::joinNames(axes) +
                                       ", found '" + axis + "'");
        }
    }
    return domain;
}

} // namespace

core::Dictionary SphDict::section(const std::string& name) const {
    return dictionary ? dictionary->subDictOrEmpty(name)
                      : Dictionary::fromString("{}", file.empty() ? "system/sphDict" : file);
}

SphDict readSphDict(const std::filesystem::path& file) {
    const auto dict = Dictionary::fromFile(file);
    dict.warnUnknownKeys({"solver", "dimensions", "particleSpacing", "domain", "kernel",
                          "equationOfState", "tensileCorrection", "viscosity", "pressureSolver",
                          "boundary", "time", "integrator", "functions", "densityDiffusion",
                          "particleShifting", "neighbourSearch"});
    SphDict s;
    s.file = file.string();
    s.dictionary = dict;
    s.solver = dict.getChoiceOr("solver", {"wcsph", "iisph"}, s.solver);
    s.dimensions = readDimensions(dict);
    if (dict.has("particleSpacing")) {
        s.particleSpacing = dict.get<double>("particleSpacing", core::positive<double>());
    }
    if (dict.has("domain")) {
        s.domain = readDomain(dict.subDict("domain"), s.dimensions);
    }

    const auto search = dict.subDictOrEmpty("neighbourSearch");
    search.warnUnknownKeys({"skin"});
    if (search.has("skin")) {
        s.neighbourSearch.skin = search.get<double>(
            "skin", {[](const double& v) { return v >= 0.0 && v < 1.0; }, "a number in [0, 1)"});
    }

    const auto kernel = dict.subDictOrEmpty("kernel");
    kernel.warnUnknownKeys({"type", "smoothingLengthRatio", "latticeCorrection"});
    s.kernel.type = kernel.getChoiceOr("type", kernels::kernelNames(), s.kernel.type);
    s.kernel.smoothingLengthRatio = kernel.getOr<double>(
        "smoothingLengthRatio", s.kernel.smoothingLengthRatio, core::positive<double>());
    s.kernel.latticeCorrection =
        kernel.getOr<bool>("latticeCorrection", s.kernel.latticeCorrection);
    if (s.kernel.smoothingLengthRatio < 1.0 || s.kernel.smoothingLengthRatio > 2.5) {
        core::warning(
            s.file + ":" + std::to_string(kernel.line("smoothingLengthRatio")) +
            ": kernel.smoothingLengthRatio = " + core::formatNumber(s.kernel.smoothingLengthRatio) +
            " is outside the usual 1 to 2.5");
    }

    const auto eos = dict.subDictOrEmpty("equationOfState");
    s.equationOfState.model =
        eos.getChoiceOr("model", eos::EquationOfStateCatalogue::names(), s.equationOfState.model);
    eos::EquationOfStateCatalogue::visit(s.equationOfState.model, [&]<class Model>() {
        eos::EquationOfStateCatalogue::warnUnusedKeys<Model>(eos, {"model"});
    });
    s.equationOfState.pressureDegree = eos.getOr<double>(
        "pressureDegree", s.equationOfState.pressureDegree, core::positive<double>());
    s.equationOfState.backgroundPressure =
        eos.getOr<double>("backgroundPressure", s.equationOfState.backgroundPressure);

    const auto tensile = dict.subDictOrEmpty("tensileCorrection");
    tensile.warnUnknownKeys(
        {"stabilityDegree", "stabilityPositiveFactor", "stabilityNegativeFactor"});
    auto& tc = s.tensileCorrection;
    tc.stabilityDegree =
        tensile.getOr<double>("stabilityDegree", tc.stabilityDegree, core::positive<double>());
    tc.stabilityPositiveFactor = tensile.getOr<double>(
        "stabilityPositiveFactor", tc.stabilityPositiveFactor, core::nonNegative<double>());
    tc.stabilityNegativeFactor = tensile.getOr<double>(
        "stabilityNegativeFactor", tc.stabilityNegativeFactor, core::nonNegative<double>());

    // The model's own keys, and the warnings for keys it does not use, are the model's
    // (models::createViscosity, when the solver is set up).
    const auto visc = dict.subDictOrEmpty("viscosity");
    auto& v = s.viscosity;
    v.model = visc.getChoiceOr("model", models::ViscosityCatalogue::names(), v.model);
    v.minimumDistanceFactor = visc.getOr<double>("minimumDistanceFactor", v.minimumDistanceFactor,
                                                 core::inOpenRange(0.0, 1.0));
    v.solution = visc.getChoiceOr("solution", {"explicit", "implicit"}, v.solution);
    const auto implicit = visc.subDictOrEmpty("implicit");
    implicit.warnUnknownKeys({"tolerance", "maxIterations"});
    v.implicitTolerance =
        implicit.getOr<double>("tolerance", v.implicitTolerance, core::positive<double>());
    v.implicitMaxIterations =
        implicit.getOr<int>("maxIterations", v.implicitMaxIterations, core::positive<int>());

    const auto ps = dict.subDictOrEmpty("pressureSolver");
    ps.warnUnknownKeys({"relaxation", "maxDensityError", "minIterations", "maxIterations",
                        "freeSurface", "relativeTolerance", "warmStart", "chebyshev"});
    auto& p = s.pressureSolver;
    // A number, or auto (the default: the solver chooses, doc/case-format.md).
    const auto numberOrAuto = [&](const std::string& key, core::Constraint<double> constraint) {
        if (!ps.has(key)) {
            return std::optional<double>();
        }
        std::string word;
        try {
            word = ps.get<std::string>(key);
        } catch (const core::InputError&) {
            // Not a scalar: get<double> below says what was expected.
        }
        if (word == "auto") {
            return std::optional<double>();
        }
        constraint.expected += " or auto";
        return std::optional<double>(ps.get<double>(key, constraint));
    };
    p.relaxation = numberOrAuto("relaxation", core::inHalfOpenRange(0.0, 1.0));
    p.maxDensityError =
        ps.getOr<double>("maxDensityError", p.maxDensityError, core::positive<double>());
    p.minIterations = ps.getOr<int>("minIterations", p.minIterations, core::nonNegative<int>());
    p.maxIterations = ps.getOr<int>("maxIterations", p.maxIterations, core::positive<int>());
    p.freeSurface = ps.getOr<bool>("freeSurface", p.freeSurface);
    p.warmStart = ps.getOr<double>("warmStart", p.warmStart, core::inClosedRange(0.0, 1.0));
    p.chebyshev = ps.getOr<double>("chebyshev", p.chebyshev, core::inRightOpenRange(0.0, 1.0));
    p.relativeTolerance =
        ps.getOr<double>("relativeTolerance", p.relativeTolerance, core::inOpenRange(0.0, 1.0));
    if (p.minIterations > p.maxIterations) {
        ps.failWith("minIterations", "minIterations (" + std::to_string(p.minIterations) +
                                         ") must not exceed maxIterations (" +
                                         std::to_string(p.maxIterations) + ")");
    }

    // The model's own keys are the model's (models::createShifting, at the solver's set-up).
    s.particleShifting.model =
        dict.subDictOrEmpty("particleShifting")
            .getChoiceOr("model", models::ShiftingCatalogue::names(), s.particleShifting.model);

    const auto diffusion = dict.subDictOrEmpty("densityDiffusion");
    diffusion.warnUnknownKeys({"model", "delta"});
    s.densityDiffusion.model = diffusion.getChoiceOr("model", models::DiffusionCatalogue::names(),
                                                     s.densityDiffusion.model);
    s.densityDiffusion.delta =
        diffusion.getOr<double>("delta", s.densityDiffusion.delta, core::nonNegative<double>());

    if (dict.has("boundary")) {
        const auto boundary = dict.subDict("boundary");
        if (boundary.has("type")) {
            s.boundaryType = boundary.get<std::string>("type");
            s.boundaryLine = boundary.line("type");
        }
    }

    const auto time = dict.subDict("time");
    time.warnUnknownKeys({"startFrom", "endTime", "writeInterval", "courantNumber", "maxDeltaT",
                          "fixedDeltaT", "logInterval"});
    auto& t = s.time;
    t.startFrom = time.getChoiceOr("startFrom", {"startTime", "latestTime"}, t.startFrom);
    t.endTime = time.get<double>("endTime", core::positive<double>());
    t.writeInterval =
        time.getOr<double>("writeInterval", t.writeInterval, core::positive<double>());
    t.courantNumber =
        time.getOr<double>("courantNumber", t.courantNumber, core::inHalfOpenRange(0.0, 1.0));
    t.maxDeltaT = time.getOr<double>("maxDeltaT", t.maxDeltaT, core::positive<double>());
    t.logInterval = time.getOr<int>("logInterval", t.logInterval, core::positive<int>());
    if (time.has("fixedDeltaT") && time.get<std::string>("fixedDeltaT") != "none") {
        t.fixedDeltaT = time.get<double>(
            "fixedDeltaT", {[](const double& x) { return x > 0.0; }, "a positive number or none"});
    }

    const auto integ = dict.subDictOrEmpty("integrator");

    auto& in = s.integrator;
    in.type = integ.getChoiceOr("type", integration::IntegratorCatalogue::names(), in.type);
    integration::IntegratorCatalogue::visit(in.type, [&]<class Integrator>() {
        integration::IntegratorCatalogue::warnUnusedKeys<Integrator>(integ, {"type"});
    });
    const auto ark = integ.subDictOrEmpty("arkode");
    ark.warnUnknownKeys({"method", "adaptive", "relativeTolerance", "absoluteTolerance"});
    in.arkodeMethod = ark.getChoiceOr("method", integration::arkodeMethodNames(), in.arkodeMethod);
    in.arkodeAdaptive = ark.getOr<bool>("adaptive", in.arkodeAdaptive);
    in.relativeTolerance =
        ark.getOr<double>("relativeTolerance", in.relativeTolerance, core::positive<double>());
    in.absoluteTolerance =
        ark.getOr<double>("absoluteTolerance", in.absoluteTolerance, core::positive<double>());
    return s;
}

} // namespace sluice::io
