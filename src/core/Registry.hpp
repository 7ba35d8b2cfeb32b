#pragma once
// Registry<Base, Args...>: choose a model by the name a user wrote in a dictionary.
//
// Registration is explicit: each library has one function that adds every model it provides
// (no self-registering statics, which static libraries drop silently; no macros). An unknown
// name is an error listing the valid ones, with a did-you-mean suggestion.
//
// Example:
//   core::Registry<Shape, const core::Dictionary&> shapes("shape");
//   shapes.add("box", [](const core::Dictionary& d) { return std::make_unique<Box>(d); });
//   auto shape = shapes.create("box", dict);

#include "Strings.hpp"

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace sluice::core {

/// Thrown by Registry::create for a name it does not know; the caller adds the file and line.
class UnknownNameError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

template <class Base, class... Args>
class Registry {
public:
    using Factory = std::function<std::unique_ptr<Base>(Args...)>;

    /// @param what  what the names name, for messages ("shape", "viscosity model")
    explicit Registry(std::string what)
        : what_(std::move(what)) {}

    void add(const std::string& name, Factory factory) {
        if (!factories_.emplace(name, std::move(factory)).second) {
            throw std::logic_error(what_ + " '" + name + "' registered twice");
        }
    }

    bool contains(const std::string& name) const { return factories_.count(name) != 0; }

    /// Valid names in alphabetical order.
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& entry : factories_) {
            out.push_back(entry.first);
        }
        return out;
    }

    std::unique_ptr<Base> create(const std::string& name, Args... args) const {
        const auto it = factories_.find(name);
        if (it == factories_.end()) {
            throw UnknownNameError(unknownNameMessage(name));
        }
        return it->second(std::forward<Args>(args)...);
    }

    std::string unknownNameMessage(const std::string& name) const {
        std::string message =
            "unknown " + what_ + " '" + name + "'; valid " + what_ + "s: " + joinNames(names());
        const std::string suggestion = closestMatch(name, names());
        if (!suggestion.empty()) {
            message += " (did you mean '" + suggestion + "'?)";
        }
        return message;
    }

    const std::string& what() const { return what_; }

private:
    std::string what_;
    std::map<std::string, Factory> factories_;
};

} // namespace sluice::core
