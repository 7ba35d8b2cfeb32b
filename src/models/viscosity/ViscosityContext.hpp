// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a viscosity model is built from besides its own keys: the case's constants, settled by
// the case set-up (solvers/common/CaseSetup.hpp). Each model's fromDict reads its own keys of
// the `viscosity:` sub-dictionary and takes what it needs from here.

#include <limits>

namespace sluice::models {

struct ViscosityContext {
    double mu = 0.0;         ///< dynamic viscosity of constant/fluidProperties [Pa s]
    double nu = 0.0;         ///< its kinematic viscosity [m^2/s]
    double rho0 = 1000.0;    ///< rest density [kg/m^3]
    double eta2 = 0.0;       ///< minimumDistanceFactor dx^2 (seed Eq. 3-21) [m^2]
    double dx = 0.0;         ///< particle spacing [m]
    double h = 0.0;          ///< smoothing length [m]
    double soundSpeed = 0.0; ///< c0 of the case [m/s]
};

/// The explicit-viscous step limit of a linear model, 0.125 h^2 / (nu stiffness), stiffness
/// how much stiffer than nu lap v the model's operator is (Morris et al. 1997 give 0.125 h^2 /
/// nu; doc/theory.md §8.5); no limit for an inviscid fluid [s].
inline double explicitViscousStep(double h, double nu, double stiffness) {
    return nu > 0.0 && stiffness > 0.0 ? 0.125 * h * h / (nu * stiffness)
                                       : std::numeric_limits<double>::max();
}

} // namespace sluice::models
