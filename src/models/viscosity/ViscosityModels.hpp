// SPDX-License-Identifier: Apache-2.0
#pragma once
// The viscosity catalogue: one list of model types drives the names valid under
// viscosity.model (with did-you-mean), the keys each model reads from `viscosity:` (a key of
// another model is a warning that names it), and the dispatch into the pair loops: a solver
// holds a ViscosityModel (a std::variant of the list) and withViscosity() calls its pair loop
// with the model's own type, so the model inlines there. Adding a model is its file plus one
// entry in ViscosityCatalogue.
//
// A model has: name; keys(); linear (whether solution: implicit can take it); fromDict<Dim>(
// viscosity dictionary, ViscosityContext, kernel); pair(); explicitStepLimit(h); describe(); and,
// when linear, coefficient(), apply() and block() for solvers/common/ImplicitViscosity.hpp.

#include "core/Catalogue.hpp"
#include "core/Dictionary.hpp"
#include "models/viscosity/ClearyViscosity.hpp"
#include "models/viscosity/MonaghanArtificialViscosity.hpp"
#include "models/viscosity/MorrisViscosity.hpp"
#include "models/viscosity/NoViscosity.hpp"
#include "models/viscosity/ViscosityContext.hpp"

#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace sluice::models {

using ViscosityCatalogue =
    core::Catalogue<MorrisViscosity, ClearyViscosity, MonaghanArtificialViscosity, NoViscosity>;
using ViscosityModel = ViscosityCatalogue::Variant;

/// The keys of `viscosity:` that are not a model's own: every model sees them.
inline std::vector<std::string> viscosityFamilyKeys() {
    return {"model", "minimumDistanceFactor", "solution", "implicit"};
}

/// The model that `viscosity:` of system/sphDict (`dict`, file and lines kept) chooses, built
/// from its own keys and the case's constants.
template <int Dim, class Kernel>
ViscosityModel createViscosity(const core::Dictionary& dict, const ViscosityContext& c,
                               const Kernel& W) {
    const std::string name =
        dict.getChoiceOr("model", ViscosityCatalogue::names(), MorrisViscosity::name);
    return ViscosityCatalogue::visit(name, [&]<class Model>() -> ViscosityModel {
        ViscosityCatalogue::warnUnusedKeys<Model>(dict, viscosityFamilyKeys());
        if (!Model::linear && dict.getOr<std::string>("solution", "explicit") == "implicit") {
            dict.failWith("solution", std::string("viscosity model ") + Model::name +
                                          " is not linear in the velocities, so it cannot be "
                                          "solved implicitly; use solution: explicit");
        }
        return Model::template fromDict<Dim>(dict, c, W);
    });
}

/// Returns f(model) with the model's own type.
template <class F>
decltype(auto) withViscosity(const ViscosityModel& model, F&& f) {
    return std::visit(std::forward<F>(f), model);
}

} // namespace sluice::models
