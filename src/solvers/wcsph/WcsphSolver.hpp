// SPDX-License-Identifier: Apache-2.0
#pragma once
// WcsphSolver: weakly compressible SPH (seed Eq. 3-10..3-21). Density by the continuity
// equation with delta-SPH diffusion, pressure by the Tait equation of state, the symmetric
// pressure gradient with Monaghan's tensile correction, Morris or Cleary viscosity, walls by a
// WallTreatment, leapfrog or symplectic Euler in time. The kernel and the dimension are
// template parameters, so every pair loop is compiled for them.
//
// A step (see integration/Leapfrog.hpp; symplecticEuler kicks dt first and 0 last):
//   kick(dt/2); updateDensity(dt); drift(dt); updateNeighbours(); computeFluidPressure();
//   updateWalls(dt); computeAcceleration(); kick(dt/2); [solveViscosity(dt)]
//
// With viscosity.solution: implicit the viscous terms leave computeAcceleration and the step
// ends with the implicit solve of Eq. 3-22 (solvers/common/ImplicitViscosity.hpp).
//
// With integrator.type: arkode a step is instead (integration/ArkodeIntegrator.hpp):
//   putInCellOrder() (in parallel: redistribute()); ARKODE's explicit Runge-Kutta step, each
//   stage calling stageRates(): findNeighbours; computeFluidPressure(); updateWalls();
//   computeAcceleration(); the density rate. (Implicit viscosity, a step of its own, is refused
//   with arkode.)

#include "integration/ArkodeIntegrator.hpp"
#include "integration/Leapfrog.hpp"
#include "kernels/Kernels.hpp"
#include "models/boundary/WallMotions.hpp"
#include "models/boundary/WallTreatment.hpp"
#include "models/corrections/ParticleShifting.hpp"
#include "models/eos/TaitEquationOfState.hpp"
#include "models/pressure/MonaghanTensileCorrection.hpp"
#include "models/pressure/SymmetricPressureGradient.hpp"
#include "particles/NeighbourSearch.hpp"
#include "postprocessing/FunctionObjects.hpp"
#include "solvers/common/CaseSetup.hpp"
#include "solvers/common/Diagnostics.hpp"
#include "solvers/common/ImplicitViscosity.hpp"
#include "solvers/common/Outflow.hpp"
#include "solvers/common/ParallelParticles.hpp"
#include "solvers/common/StepSolver.hpp"

#include <iosfwd>
#include <memory>
#include <optional>

namespace sluice::wcsph {

template <int Dim, class Kernel>
class WcsphSolver final : public solvers::StepSolver {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;

    WcsphSolver(solvers::CaseData<Dim> data, std::ostream& log);

    double time() const override { return time_; }
    std::size_t particleCount() const override { return particleCount_; }
    std::size_t fluidParticleCount() const override { return fluidCount_; }
    double particleSpacing() const override { return dx_; }
    double smoothingLength() const override { return h_; }
    std::string timeStepLimit() const override;
    double stableTimeStep() const override;
    std::vector<solvers::TimeStepCriterion> timeStepCriteria() const override;
    void advance(double dt, double newTime) override;
    solvers::StepReport report() const override;
    void write(const std::filesystem::path& caseDir) const override;
    void keepGoodState() override;
    void writeGoodState(const std::filesystem::path& caseDir) const override;
    std::optional<std::string> diagnoseBlowUp() const override;
    const parallel::Communicator* communicator() const override {
        return parallel_ ? &parallel_->communicator() : nullptr;
    }

    // For tests and benchmarks.
    const particles::ParticleSet<Dim>& particles() const { return set_; }
    const std::vector<Vec>& acceleration() const { return acceleration_; }
    const Kernel& kernel() const { return W_; }
    /// Neighbour pairs of the last search (each pair once).
    double pairCount() const { return 0.5 * static_cast<double>(search_.entryCount()); }
    long neighbourListings() const { return search_.listings(); }
    /// neighbourSearch.skin when the case gives none: WCSPH's steps move a particle a small
    /// part of the skin (0.4 dx / c0 each), so the lists last many steps (doc/theory.md §1.4).
    static constexpr double defaultSkin = 0.1;
    double soundSpeed() const { return eos_.soundSpeed(); }
    /// Milliseconds spent in each stage so far.
    struct StageTimes {
        double neighbours = 0, density = 0, walls = 0, forces = 0, integration = 0, viscosity = 0;
    };
    const StageTimes& stageTimes() const { return stageTimes_; }

private:
    // Set-up.
    static void refuseCombinations(const io::SphDict& sph);
    void countParticles(); ///< particleCount_ and fluidCount_, over every rank
    void createWalls(const solvers::CaseData<Dim>& data);
    void createArkode(const solvers::CaseData<Dim>& data);
    void createArkodeIntegrator(); ///< for the particles there are now
    /// Whether the start file holds what a restart needs to continue bit for bit.
    static bool continues(const solvers::CaseData<Dim>& data);
    void startArrays(const solvers::CaseData<Dim>& data); ///< acceleration_, densityRate_
    void startAcceleration(const solvers::CaseData<Dim>& data);
    void writeBanner(std::ostream& log, const solvers::CaseData<Dim>& data) const;
    std::string latticeStability() const;
    // The stages of a step, in order.
    void kick(double dt);
    void updateDensity(double dt);
    void drift(double dt);
    void updateNeighbours();
    /// Parallel: the owned particles to their ranks, in cell order there, the ghosts after
    /// them, and the owned particles' lists.
    void redistribute();
    void computeFluidPressure();
    void updateWalls(double t, double dt);
    void computeAcceleration();
    void solveViscosity(double dt);
    /// How the walls enter the implicit viscous step.
    typename solvers::ImplicitViscosity<Dim>::WallVelocity viscousWalls() const;
    void removeEscapedParticles(); ///< those that left the allowed region (Outflow.hpp)
    /// The function objects due now: serially, or by rank 0 on every rank's particles.
    void executeFunctions(bool force = false);
    /// Neighbour b's term in dv_a/dt as the last computeAcceleration had it (forces).
    typename postprocessing::Physics<Dim>::PairAcceleration pairAcceleration(std::size_t a,
                                                                             std::size_t b) const;
    // integrator arkode
    void advanceArkode(double dt, double newTime);
    void putInCellOrder();
    void reorderByCell(); ///< putInCellOrder() without its timer
    void stageRates(double t, integration::ParticleState<Dim>& y,
                    integration::ParticleState<Dim>& rates);
    /// Parallel: throws when a stage moved a particle beyond the ghosts' reach.
    void checkStageReach() const;
    double physicalStableStep() const;
    void computeDensityRate();

    struct Snapshot {
        particles::ParticleSet<Dim> set;
        std::size_t owned = 0; ///< the particles of this rank: the first `owned` of set
        std::vector<Vec> acceleration;
        std::vector<double> densityRate;
        double time = 0.0;
        double maxViscousRate = 0.0;
        std::vector<Vec> viscousChange;
        double arkodeNextStep = 0.0;
        typename solvers::Outflow<Dim>::Totals removed;
    };
    using Outflow = solvers::Outflow<Dim>;
    io::Extras extras(std::size_t count, const std::vector<Vec>& acceleration,
                      const std::vector<double>& densityRate, double maxViscousRate,
                      const std::vector<Vec>& viscousChange, double arkodeNextStep,
                      const typename Outflow::Totals& removed) const;
    /// The time directory of a state: serially, or with every rank's owned particles.
    void writeState(const std::filesystem::path& caseDir, double time,
                    const particles::ParticleSet<Dim>& set, std::size_t owned,
                    const io::Extras& extras) const;
    /// This rank's particles: all of them, or the owned ones of a parallel run.
    std::size_t ownedCount() const { return parallel_ ? parallel_->owned() : set_.size(); }

    particles::ParticleSet<Dim> set_;
    std::vector<Vec> acceleration_;    ///< dv/dt at the end of the last step [m/s^2]
    std::vector<double> densityRate_;  ///< drho/dt of the last step (for output)
    std::vector<Vec> viscousVelocity_; ///< what the viscous terms see of each particle
    std::vector<double> pOverRho2_;    ///< P / rho^2, P absolute
    std::vector<double> tensileR_;     ///< R_a (Eq. 3-17), when the tensile correction is on
    particles::GatherBuffer gather_;   ///< through which the particles' arrays are put in order
    models::ShiftScratch<Dim> shiftScratch_;
    Snapshot good_;

    Kernel W_;
    particles::NeighbourSearch<Dim> search_;
    mutable bool wroteState_ = false; ///< write() was called: the next step lists again
    std::optional<particles::PeriodicDomain<Dim>> domain_;
    eos::TaitEquationOfState eos_;
    models::MonaghanTensileCorrection tensile_;
    models::SymmetricPressureGradient pressureGradient_; ///< Eq. 3-13, kernel.latticeCorrection
    std::unique_ptr<models::WallTreatment<Dim, Kernel>> walls_;
    std::unique_ptr<solvers::ImplicitViscosity<Dim>> implicitViscosity_; ///< when implicit
    typename solvers::ImplicitViscosity<Dim>::Result lastViscousSolve_;
    std::unique_ptr<integration::ArkodeIntegrator<Dim>> arkode_; ///< integrator arkode
    integration::RankReductions arkodeRanks_; ///< a parallel run's, for ARKODE's norms
    std::vector<Vec> stepStart_; ///< parallel arkode: the positions at the step's start
    typename integration::ArkodeIntegrator<Dim>::Settings arkodeSettings_;
    typename integration::ArkodeIntegrator<Dim>::Stats arkodeStats_;
    double arkodeNextStep_ = 0.0; ///< ARKODE's proposed step (adaptive), written for restarts
    bool mirroredWalls_ = false;  ///< Adami walls: no-slip by mirroring the fluid's velocity
    std::string wallType_;        ///< boundary.type
    integration::Scheme scheme_;
    models::ViscosityModel viscosity_; ///< viscosity.model with its own keys
    std::string diffusionModel_;
    Vec gravity_;
    solvers::Outflow<Dim> outflow_; ///< the allowed region, what left it
    solvers::WallLeaks<Dim, Kernel> leaks_;

    double dx_;               ///< [m]
    double h_;                ///< [m]
    double eta2_;             ///< [m^2]
    double viscousStepLimit_; ///< the explicit viscous terms' stable step [s]
    double delta_;
    double courant_;
    double maxDeltaT_;
    std::optional<double> fixedDeltaT_;
    double time_ = 0.0;
    std::vector<io::RegionRange> regions_; ///< particleGen's regions, written with every state
    std::unique_ptr<postprocessing::FunctionObjects<Dim>> functions_; ///< system/sphDict functions
    std::optional<models::WallMotions<Dim>> motions_;       ///< moving walls with a motion law
    std::vector<Vec> wallAcceleration_;                     ///< theirs, for the wall treatment
    models::ShiftingModel shifting_ = models::NoShifting{}; ///< particleShifting
    void shiftParticles();
    double maxViscousRate_ = 0.0;
    std::size_t fluidCount_ = 0;
    StageTimes stageTimes_;
    std::unique_ptr<solvers::ParallelParticles<Dim>> parallel_; ///< -parallel
    std::size_t particleCount_ = 0;                             ///< on every rank
    std::string latticeStability_;                              ///< for the banner
    mutable bool warnedFixedStep_ = false;
    mutable std::string stepLimit_; ///< what set the last stableTimeStep(), for the log
};

/// Builds the WCSPH solver for a case: dimension and kernel from system/sphDict.
std::unique_ptr<solvers::StepSolver> createWcsphSolver(const std::filesystem::path& caseDir,
                                                       const io::SphDict& sph, std::ostream& log,
                                                       const solvers::SetupMode& mode = {});

} // namespace sluice::wcsph
