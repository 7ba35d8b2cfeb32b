// SPDX-License-Identifier: Apache-2.0
#pragma once
// Tait (Cole) equation of state with background pressure, seed Eq. 3-12 (doc/theory.md §4.1):
//
//   p = p_bg + (rho0 c0^2 / gamma) [ (rho / rho0)^gamma - 1 ]          [Pa]
//
// rho0 rest density [kg/m^3], c0 reference sound speed [m/s], gamma = pressureDegree [-],
// p_bg = backgroundPressure [Pa]. Reported pressures are gauge pressures (without p_bg), so
// pressure() returns p - p_bg and density() inverts that.
//
// Example specification:
//   constant/fluidProperties:  density: 1000   soundSpeed: auto
//   system/sphDict:
//     equationOfState:
//       model: tait             # the only one, the default
//       pressureDegree: 7
//       backgroundPressure: 0
//
// References: R.H. Cole (1948), Underwater Explosions, Princeton University Press;
// J.J. Monaghan (1994), Simulating free surface flows with SPH, J. Comput. Phys. 110:399-406.

#include <cmath>
#include <string>
#include <vector>

namespace sluice::eos {

class TaitEquationOfState {
public:
    static constexpr const char* name = "tait";
    static std::vector<std::string> keys() { return {"pressureDegree", "backgroundPressure"}; }

    TaitEquationOfState(double rho0, double c0, double gamma, double backgroundPressure = 0.0)
        : rho0_(rho0)
        , c0_(c0)
        , gamma_(gamma)
        , pBackground_(backgroundPressure)
        , B_(rho0 * c0 * c0 / gamma) {}

    /// Gauge pressure p - p_bg at density rho [Pa].
    double pressure(double rho) const { return B_ * (std::pow(rho / rho0_, gamma_) - 1.0); }

    /// Absolute pressure p, with the background pressure, as it enters Eq. 3-13 [Pa].
    double absolutePressure(double rho) const { return pBackground_ + pressure(rho); }

    /// The density whose gauge pressure is p [kg/m^3]; the inverse of pressure().
    double density(double gaugePressure) const {
        return rho0_ * std::pow(1.0 + gaugePressure / B_, 1.0 / gamma_);
    }

    double restDensity() const { return rho0_; }
    double soundSpeed() const { return c0_; }
    double pressureDegree() const { return gamma_; }
    double backgroundPressure() const { return pBackground_; }

private:
    double rho0_;        ///< [kg/m^3]
    double c0_;          ///< [m/s]
    double gamma_;       ///< [-]
    double pBackground_; ///< [Pa]
    double B_;           ///< rho0 c0^2 / gamma [Pa]
};

} // namespace sluice::eos
