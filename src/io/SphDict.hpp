// SPDX-License-Identifier: Apache-2.0
#pragma once
// system/sphDict: method, models and time control, read and checked in one place so that every
// application gives the same message for the same mistake. Keys and defaults are those of the
// case format (doc/case-format.md, with comments in etc/caseDicts/sphDict).

#include "core/Dictionary.hpp"

#include <Eigen/Core>

#include <array>
#include <filesystem>
#include <optional>
#include <string>

namespace sluice::io {

struct DomainSettings {
    Eigen::Vector3d min = Eigen::Vector3d::Zero();
    Eigen::Vector3d max = Eigen::Vector3d::Zero();
    std::array<bool, 3> periodic{};
};

struct SphDict {
    std::string file;
    /// The dictionary as read, with the file and line of every entry, for the models that read
    /// their own keys and for errors found after reading; absent for a SphDict made in code.
    std::optional<core::Dictionary> dictionary;
    /// The sub-dictionary `name` of `dictionary` (errors name its lines), or an empty one.
    core::Dictionary section(const std::string& name) const;
    std::string solver = "wcsph"; ///< wcsph | iisph
    int dimensions = 2;
    std::optional<double> particleSpacing; ///< [m]; else from 0/particles.vtp
    std::optional<DomainSettings> domain;

    struct Kernel {
        std::string type = "wendlandC2";
        double smoothingLengthRatio = 1.39; ///< h / dx (doc/theory.md §5.5)
        bool latticeCorrection = true;      ///< the pressure gradient's lattice scale (§5.4)
    } kernel;

    struct NeighbourSearch {
        /// Verlet skin over the kernel's support radius: the neighbour lists hold the pairs
        /// within (1 + skin) times the support, and are made again only when a particle has
        /// moved half the skin (particles/NeighbourSearch.hpp); 0 lists every step. Empty: the
        /// solver's default (WcsphSolver::defaultSkin, IisphSolver::defaultSkin).
        std::optional<double> skin;
    } neighbourSearch;

    struct EquationOfState {
        std::string model = "tait";      ///< a name of eos::EquationOfStateCatalogue
        double pressureDegree = 7.0;     ///< gamma
        double backgroundPressure = 0.0; ///< p_bg [Pa]
    } equationOfState;

    struct TensileCorrection {
        double stabilityDegree = 4.0;         ///< n
        double stabilityPositiveFactor = 0.0; ///< K_pos
        double stabilityNegativeFactor = 0.0; ///< K_neg
    } tensileCorrection;

    /// The keys every viscosity model sees; a model's own keys (clearyFactor, alpha, ...) it
    /// reads itself from section("viscosity") (models/viscosity/ViscosityModels.hpp).
    struct Viscosity {
        std::string model = "morris";        ///< a name of models::ViscosityCatalogue
        double minimumDistanceFactor = 0.01; ///< eta^2 = factor dx^2 (Eq. 3-21)
        std::string solution = "explicit";   ///< explicit | implicit
        double implicitTolerance = 1.0e-6;
        int implicitMaxIterations = 200;
    } viscosity;

    struct PressureSolver {
        /// omega of the Jacobi sweep; empty: auto, min(0.5, 0.85 x 2 / mu_max) of the lattice
        std::optional<double> relaxation;
        double maxDensityError = 0.001;
        int minIterations = 2;
        int maxIterations = 100;
        bool freeSurface = true;         ///< false: a fully periodic domain (iisph/projectPressure)
        double relativeTolerance = 1e-4; ///< freeSurface false: GMRES's residual over the source
        double warmStart = 0.5;          ///< first iterate / last step's pressure (pressureSolve)
        double chebyshev = 0.0;          ///< rho of the Chebyshev semi-iteration; 0: plain sweeps
    } pressureSolver;

    /// The model's own keys it reads itself (models/corrections/ParticleShifting.hpp).
    struct ParticleShifting {
        std::string model = "none"; ///< a name of models::ShiftingCatalogue
    } particleShifting;

    struct DensityDiffusion {
        std::string model = "fourtakas"; ///< a name of models::DiffusionCatalogue
        double delta = 0.1;              ///< delta of delta-SPH [-]
    } densityDiffusion;

    std::optional<std::string> boundaryType; ///< empty: the solver's default
    int boundaryLine = 0;

    struct Time {
        std::string startFrom = "startTime"; ///< startTime | latestTime
        double endTime = 1.0;                ///< [s]
        double writeInterval = 0.05;         ///< [s]
        double courantNumber = 0.25;
        double maxDeltaT = 1.0e-3;         ///< [s]
        std::optional<double> fixedDeltaT; ///< [s]
        int logInterval = 1;               ///< the log shows every Nth step (and the last)
    } time;

    struct Integrator {
        std::string type = "leapfrog"; ///< leapfrog | symplecticEuler | arkode
        std::string arkodeMethod =
            "ARKODE_BOGACKI_SHAMPINE_4_2_3"; ///< third order: see ArkodeIntegrator.hpp
        bool arkodeAdaptive = false;
        double relativeTolerance = 1.0e-4;
        double absoluteTolerance = 1.0e-8;
    } integrator;
};

/// Reads and checks system/sphDict; problems are core::InputError, unknown keys warnings.
SphDict readSphDict(const std::filesystem::path& file);

/// Reads only `dimensions` (2 or 3) of a dictionary file.
int readDimensions(const core::Dictionary& dict);

} // namespace sluice::io
