// SPDX-License-Identifier: Apache-2.0
#pragma once
// constant/fluidProperties: the fluid material (case format, "constant/fluidProperties").
//
// Example specification:
//   density: 1000            # rho0 [kg/m^3] (required)
//   dynamicViscosity: 1.0e-3 # mu [Pa s]; or kinematicViscosity: nu [m^2/s] (at most one)
//   soundSpeed: auto         # c0 [m/s], or auto: 10 max(sqrt(2 |g| H), U_max0)
//   referenceVelocity: 2.0   # optional U for soundSpeed: auto [m/s]
//   gravity: [0, -9.81, 0]   # [m/s^2]

#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <string>

namespace sluice::io {

struct FluidProperties {
    double density = 1000.0;                  ///< rho0 [kg/m^3]
    double kinematicViscosity = 1.0e-6;       ///< nu [m^2/s]
    std::optional<double> soundSpeed;         ///< c0 [m/s]; empty for 'auto'
    std::optional<double> referenceVelocity;  ///< U for soundSpeed: auto [m/s]
    Eigen::Vector3d gravity{0.0, -9.81, 0.0}; ///< [m/s^2], z = 0 in 2D
    std::string file;                         ///< where it was read from, for messages
    int soundSpeedLine = 0;                   ///< line of soundSpeed, for messages

    double dynamicViscosity() const { return kinematicViscosity * density; } ///< [Pa s]
};

FluidProperties readFluidProperties(const std::filesystem::path& file, int dimensions);

/// The sound speed soundSpeed: auto chooses, 10 max(sqrt(2 |g| H), U) [m/s], and the words that
/// say why (for the log). Throws core::InputError when both |g| H and U are zero.
struct SoundSpeedChoice {
    double value;
    std::string reason;
};
SoundSpeedChoice autoSoundSpeed(const FluidProperties& fluid, double fluidHeight, double maxSpeed);

} // namespace sluice::io
