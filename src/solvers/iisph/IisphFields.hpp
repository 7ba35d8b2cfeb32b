// SPDX-License-Identifier: Apache-2.0
#pragma once
// The per-particle arrays of the IISPH step (Ihmsen et al. 2014; doc/theory.md §10), shared by its
// stages computeDensity, predictAdvection, pressureSolve and integration.

#include "models/pressure/SymmetricPressureGradient.hpp"

#include <Eigen/Core>

#include <functional>
#include <limits>
#include <vector>

namespace sluice::iisph {

template <int Dim>
struct IisphFields {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    /// The fluid's a_np (gravity + viscosity) [m/s^2] from computeNonPressureAcceleration, made
    /// v* = v + dt a_np [m/s] in place by predictAdvection (one array for both: a_np is not
    /// needed after it).
    std::vector<Vec> advectedVelocity;
    std::vector<double> advectedDensity;      ///< rho*, the density v* alone gives [kg/m^3]
    std::vector<double> aii;                  ///< diagonal of the pressure system [kg/(Pa m^3)]
    std::vector<Vec> pressureAcceleration;    ///< a^p of the current pressures [m/s^2]
    std::vector<double> nextPressure;         ///< the iterate p^{l-1} of the solve's sweeps [Pa]
    std::vector<double> pressureOverDensity2; ///< p / rho^2 of pressureAcceleration [m^5/(kg s^2)]
    models::SymmetricPressureGradient pressureGradient; ///< Eq. 3-13 with its lattice scale

    void resize(std::size_t n) {
        advectedVelocity.assign(n, Vec::Zero());
        advectedDensity.assign(n, 0.0);
        aii.assign(n, 0.0);
        pressureAcceleration.assign(n, Vec::Zero());
        nextPressure.assign(n, 0.0);
    }
};

/// What a parallel run's stages do beside the serial ones (solvers/common/ParallelParticles.hpp):
/// the rows of the owned particles only, the ghosts' values from their owners after a stage
/// that forms them from neighbours, and sums over the ranks. Serially: all rows, nothing else.
template <int Dim>
struct RankExchange {
    std::size_t owned = std::numeric_limits<std::size_t>::max(); ///< the rows this rank sums
    std::function<void(std::vector<double>&)> refreshScalars;
    std::function<void(std::vector<Eigen::Matrix<double, Dim, 1>>&)> refreshVectors;
    std::function<double(double)> sum; ///< over the ranks

    void refresh(std::vector<double>& v) const {
        if (refreshScalars) {
            refreshScalars(v);
        }
    }
    void refresh(std::vector<Eigen::Matrix<double, Dim, 1>>& v) const {
        if (refreshVectors) {
            refreshVectors(v);
        }
    }
    double total(double x) const { return sum ? sum(x) : x; }
};

} // namespace sluice::iisph
