// SPDX-License-Identifier: Apache-2.0
#pragma once
// The particle-shifting catalogue, for particleShifting.model: each model reads its own keys of
// `particleShifting:`, and a solver holds the one chosen as a ShiftingModel. Adding a model is
// its file plus one entry in ShiftingCatalogue. A model has: name; keys(); fromDict();
// coefficient(); and the pieces that let a solver's pair loop at the step's positions form its
// sums: Sums<Dim>, prepare(), addPair(), finish(), then move() (SunParticleShifting::shift runs
// them in a pair loop of its own, which the tests compare the solvers' loops with).
//
// Example specification (system/sphDict):
//   particleShifting:
//     model: sun          # sun | none (the default)

#include "core/Catalogue.hpp"
#include "models/corrections/SunParticleShifting.hpp"

#include <variant>

namespace sluice::models {

/// particleShifting.model: none: the particles move with the flow alone.
struct NoShifting {
    static constexpr const char* name = "none";
    static std::vector<std::string> keys() { return {}; }
    static NoShifting fromDict(const core::Dictionary&) { return {}; }
    double coefficient() const { return 0.0; }
    template <int Dim>
    struct Sums {};
    template <int Dim, class Kernel>
    void prepare(const particles::ParticleSet<Dim>&, const Kernel&, double,
                 ShiftScratch<Dim>&) const {}
    template <int Dim, class Kernel>
    void addPair(Sums<Dim>&, const Kernel&, const Eigen::Matrix<double, Dim, 1>&, double,
                 const Eigen::Matrix<double, Dim, 1>&, const ShiftScratch<Dim>&,
                 std::size_t) const {}
    template <int Dim>
    void finish(const Sums<Dim>&, std::size_t, ShiftScratch<Dim>&) const {}
    template <int Dim, class Kernel>
    SunParticleShifting::Result move(particles::ParticleSet<Dim>&,
                                     const particles::NeighbourSearch<Dim>&, const Kernel&, double,
                                     double, ShiftScratch<Dim>&) const {
        return {};
    }
};

using ShiftingCatalogue = core::Catalogue<SunParticleShifting, NoShifting>;
using ShiftingModel = ShiftingCatalogue::Variant;

/// The model `particleShifting:` chooses (file and lines kept), built from its own keys.
inline ShiftingModel createShifting(const core::Dictionary& dict) {
    const std::string name = dict.getChoiceOr("model", ShiftingCatalogue::names(), "none");
    return ShiftingCatalogue::visit(name, [&]<class Model>() -> ShiftingModel {
        ShiftingCatalogue::warnUnusedKeys<Model>(dict, {"model"});
        return Model::fromDict(dict);
    });
}

/// Whether the model moves particles at all.
inline bool shifts(const ShiftingModel& model) {
    return !std::holds_alternative<NoShifting>(model);
}

} // namespace sluice::models
