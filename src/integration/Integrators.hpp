// SPDX-License-Identifier: Apache-2.0
#pragma once
// The integrator catalogue, for integrator.type: leapfrog (kick-drift-kick, the default),
// symplecticEuler (kick then drift) and arkode (SUNDIALS ARKODE's explicit Runge-Kutta tables,
// its keys under integrator.arkode; ArkodeIntegrator.hpp). doc/theory.md §8. The step of each is
// the solver's (WcsphSolver::advance); the catalogue gives the names and which keys each reads.
//
// Example specification (system/sphDict):
//   integrator:
//     type: leapfrog

#include "core/Catalogue.hpp"

#include <string>
#include <vector>

namespace sluice::integration {

struct LeapfrogIntegrator {
    static constexpr const char* name = "leapfrog";
    static std::vector<std::string> keys() { return {}; }
};

struct SymplecticEulerIntegrator {
    static constexpr const char* name = "symplecticEuler";
    static std::vector<std::string> keys() { return {}; }
};

struct ArkodeIntegratorType {
    static constexpr const char* name = "arkode";
    static std::vector<std::string> keys() { return {"arkode"}; }
};

using IntegratorCatalogue =
    core::Catalogue<LeapfrogIntegrator, SymplecticEulerIntegrator, ArkodeIntegratorType>;

} // namespace sluice::integration
