// SPDX-License-Identifier: Apache-2.0
#pragma once
// Catalogue<Models...>: one list of model types per family (kernels, viscosity models, ...) that
// drives everything that needs to know the family's models: the valid names (with a
// did-you-mean suggestion for a wrong one), the keys each model reads from its
// sub-dictionary, and the compile-time dispatch from a name to the model's type, so that pair
// loops are compiled for the model chosen. Adding a model is one file plus one entry in its
// family's list; no other code knows its name or its keys. (OpenFOAM's run-time selection
// tables do the same job with self-registering statics and macros; a type list needs neither.)
//
// A model type has
//   static constexpr const char* name;     the name a user writes ("morris", "wendlandC2")
// and, where its family reads keys for it,
//   static std::vector<std::string> keys(); the keys of its own in the family's sub-dictionary.
// Families whose models are chosen per step (kernels, viscosity, density diffusion) dispatch
// with visit() or a Variant, so the model inlines into the pair loops; families used through a
// base class (wall treatments, function objects, shapes) take create<Base>(name, args...).
// Lists are in alphabetical order where the names are listed to users in that order.
//
// Example:
//   using Viscosities = core::Catalogue<MorrisViscosity, ClearyViscosity, NoViscosity>;
//   Viscosities::names();                                   // {"morris", "cleary", "none"}
//   Viscosities::visit("cleary", [&]<class Model>() { ... }); // Model = ClearyViscosity
//   Viscosities::Variant v = Viscosities::visit("morris", [&]<class M>() -> Viscosities::Variant {
//       return M::fromDict(dict); });

#include "core/Dictionary.hpp"
#include "core/Log.hpp"
#include "core/Strings.hpp"

#include <algorithm>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace sluice::core {

/// Thrown for a name a catalogue does not know; the caller adds the file and line.
class UnknownNameError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

template <class... Models>
class Catalogue {
    static_assert(sizeof...(Models) > 0, "a catalogue lists at least one model");

public:
    /// One object of any of the models, for a solver that holds the model it was given.
    using Variant = std::variant<Models...>;

    /// The valid names, in the order of the list.
    static std::vector<std::string> names() { return {Models::name...}; }

    static bool contains(const std::string& name) { return ((name == Models::name) || ...); }

    /// "unknown <what> 'name'; valid <what>s: a, b (did you mean 'b'?)"
    static std::string unknownNameMessage(const std::string& what, const std::string& name) {
        std::string message =
            "unknown " + what + " '" + name + "'; valid " + what + "s: " + joinNames(names());
        const std::string suggestion = closestMatch(name, names());
        if (!suggestion.empty()) {
            message += " (did you mean '" + suggestion + "'?)";
        }
        return message;
    }

    /// A new object of the model called `name`, Model(args...), for a family chosen at run time
    /// through its base class (wall treatments, function objects, particleGen shapes).
    template <class Base, class... Args>
    static std::unique_ptr<Base> create(const std::string& name, Args&&... args) {
        return visit(name, [&]<class Model>() -> std::unique_ptr<Base> {
            return std::make_unique<Model>(std::forward<Args>(args)...);
        });
    }

    /// Returns f.template operator()<Model>() for the model called `name`; an unknown name
    /// throws UnknownNameError (callers check names with Dictionary::getChoice first).
    template <class F>
    static decltype(auto) visit(const std::string& name, F&& f) {
        return visitFrom<F, Models...>(name, f);
    }

    /// The keys some model of the list reads, other than `model`'s own: for the warning that
    /// a key belongs to another model than the one chosen.
    template <class Model>
    static std::vector<std::string> othersKeys() {
        std::vector<std::string> keys;
        (appendKeysUnless<Models, Model>(keys), ...);
        return keys;
    }

    /// Warnings for the keys of `dict` that neither the family (`familyKeys`) nor the chosen
    /// model reads: a key of another model says which model reads it, any other key gets the
    /// usual unknown-key warning with a did-you-mean suggestion.
    template <class Model>
    static void warnUnusedKeys(const Dictionary& dict, std::vector<std::string> familyKeys) {
        const auto own = Model::keys();
        familyKeys.insert(familyKeys.end(), own.begin(), own.end());
        const auto others = othersKeys<Model>();
        for (const auto& key : dict.keys()) {
            const bool mine =
                std::find(familyKeys.begin(), familyKeys.end(), key) != familyKeys.end();
            if (!mine && std::find(others.begin(), others.end(), key) != others.end()) {
                warning(dict.file() + ":" + std::to_string(dict.line(key)) + ": key '" +
                        dict.keyPath(key) + "' is ignored: " + Model::name +
                        " does not use it (it is read by " + readersOf(key) + ")");
            }
        }
        familyKeys.insert(familyKeys.end(), others.begin(), others.end());
        dict.warnUnknownKeys(familyKeys);
    }

private:
    template <class F, class First, class... Rest>
    static decltype(auto) visitFrom(const std::string& name, F& f) {
        if (name == First::name) {
            return f.template operator()<First>();
        }
        if constexpr (sizeof...(Rest) > 0) {
            return visitFrom<F, Rest...>(name, f);
        } else {
            throw UnknownNameError("unknown name '" + name +
                                   "'; valid names: " + joinNames(names()));
        }
    }

    template <class M, class Chosen>
    static void appendKeysUnless(std::vector<std::string>& keys) {
        if constexpr (!std::is_same_v<M, Chosen>) {
            for (const auto& key : M::keys()) {
                if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
                    keys.push_back(key);
                }
            }
        }
    }

    static std::string readersOf(const std::string& key) {
        std::vector<std::string> readers;
        const auto add = [&]<class M>() {
            const auto keys = M::keys();
            if (std::find(keys.begin(), keys.end(), key) != keys.end()) {
                readers.push_back(M::name);
            }
        };
        (add.template operator()<Models>(), ...);
        return joinNames(readers);
    }
};

} // namespace sluice::core
