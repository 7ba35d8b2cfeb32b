// SPDX-License-Identifier: Apache-2.0
#pragma once
// IisphSolver: implicit incompressible SPH of Ihmsen, Cornelis, Solenthaler, Horvath & Teschner
// (2014), doc/theory.md §10, walls by the pressure Adami et al. (2012) extrapolate
// (extrapolateWallPressure.hpp). A step (Algorithm 2 of the paper):
//
//   updateNeighbours() (with the pair kernels); computeDensity(); computeNonPressureAcceleration();
//   predictAdvection(dt); pressureSolve(dt); integration(dt);
//
// With viscosity.solution: implicit the viscous terms leave computeNonPressureAcceleration and
// integration solves Eq. 3-22 after the pressure update and before the drift, as Rocky orders
// it (solvers/common/ImplicitViscosity.hpp). With particleShifting: sun the particles are
// shifted after the velocity update and before the drift, on the step's neighbour lists and
// densities (models/corrections/SunParticleShifting.hpp). With pressureSolver.freeSurface: false
// (a fully periodic domain) pressureSolve projects instead (projectPressure.hpp: GMRES on a
// compact Laplacian, pressures of zero mean). No tensile correction (the seed says so);
// the time step is the velocity CFL of the decisions table, courantNumber h / max|v|, with the
// explicit-viscous limit (explicit viscosity only) and maxDeltaT. The state a restart needs is
// the positions, the velocities and the last pressures (the warm start), all of them in
// particles.vtp, and with implicit viscosity its warm start, viscousAcceleration.
//
// Reference: M. Ihmsen, J. Cornelis, B. Solenthaler, C. Horvath, M. Teschner (2014), Implicit
// incompressible SPH, IEEE Trans. Vis. Comput. Graph. 20(3):426-435.

#include "io/SphDict.hpp"
#include "kernels/Kernels.hpp"
#include "models/boundary/WallMotions.hpp"
#include "models/corrections/ParticleShifting.hpp"
#include "particles/NeighbourSearch.hpp"
#include "postprocessing/FunctionObjects.hpp"
#include "solvers/common/CaseSetup.hpp"
#include "solvers/common/Diagnostics.hpp"
#include "solvers/common/ImplicitViscosity.hpp"
#include "solvers/common/Outflow.hpp"
#include "solvers/common/ParallelParticles.hpp"
#include "solvers/common/StepSolver.hpp"
#include "solvers/iisph/IisphFields.hpp"
#include "solvers/iisph/PairKernels.hpp"
#include "solvers/iisph/extrapolateWallPressure.hpp"
#include "solvers/iisph/pressureSolve.hpp"
#include "solvers/iisph/projectPressure.hpp"

#include <iosfwd>
#include <memory>
#include <optional>

namespace sluice::iisph {

template <int Dim, class Kernel>
class IisphSolver final : public solvers::StepSolver {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;

    IisphSolver(solvers::CaseData<Dim> data, std::ostream& log);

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
    std::optional<std::string> diagnoseBlowUp() const override {
        const auto bad = solvers::diagnoseFluid(set_, rho0_, leaks_, search_);
        return parallel_ ? parallel_->communicator().first(bad) : bad;
    }
    const parallel::Communicator* communicator() const override {
        return parallel_ ? &parallel_->communicator() : nullptr;
    }

    // For tests and benchmarks.
    const particles::ParticleSet<Dim>& particles() const { return set_; }
    const PressureSolveResult& lastSolve() const { return lastSolve_; }
    const Kernel& kernel() const { return W_; }
    double pairCount() const { return 0.5 * static_cast<double>(search_.entryCount()); }
    long neighbourListings() const { return search_.listings(); }
    /// neighbourSearch.skin when the case gives none: at the velocity CFL a step moves the
    /// fastest particle 0.3 h, more than half a skin of 0.1, so lists would not last and their
    /// extra pairs would cost every pressure sweep (doc/theory.md §1.4).
    static constexpr double defaultSkin = 0.0;
    long pressureIterations() const { return iterationsTotal_; }
    /// Milliseconds spent in each stage so far.
    struct StageTimes {
        double neighbours = 0, density = 0, advection = 0, pressure = 0, integration = 0,
               viscosity = 0;
    };
    const StageTimes& stageTimes() const { return stageTimes_; }

private:
    // Set-up.
    static void refuseCombinations(const io::SphDict& sph);
    void countParticles(); ///< particleCount_ and fluidCount_, over every rank
    /// This rank's particles: all of them, or the owned ones of a parallel run.
    std::size_t ownedCount() const { return parallel_ ? parallel_->owned() : set_.size(); }
    /// The exchanges of a parallel run's stages (nothing serially).
    RankExchange<Dim> rankExchange() const;
    void executeFunctions(bool force = false);
    void writeState(const std::filesystem::path& caseDir, double time,
                    const particles::ParticleSet<Dim>& set, std::size_t owned,
                    const io::Extras& extras) const;
    void setUpPressureSolve(const io::SphDict& sph, std::ostream& log);
    void setIncompressibleMasses();
    void writeBanner(std::ostream& log, const solvers::CaseData<Dim>& data) const;
    // The stages of a step, in order.
    void updateNeighbours();
    void computeDensity();
    void computeNonPressureAcceleration();
    void predictAdvection(double dt);
    void pressureSolve(double dt);
    void integration(double dt); ///< with solveViscosity between the velocity and the drift
    void solveViscosity(double dt);
    void removeEscapedParticles(); ///< those that left the allowed region (Outflow.hpp)
    /// Neighbour b's term in dv_i/dt (forces): pressure and viscous parts.
    typename postprocessing::Physics<Dim>::PairAcceleration pairAcceleration(std::size_t i,
                                                                             std::size_t b) const;
    /// What a time directory holds beside the contract: regions, the viscous warm start of the
    /// first count particles (a parallel run's owned ones).
    io::Extras extras(const particles::ParticleSet<Dim>& set, std::size_t count,
                      const std::vector<Vec>& change,
                      const typename solvers::Outflow<Dim>::Totals& removed) const;

    /// sum of W over a full lattice of spacing dx around one site, itself included.
    double latticeKernelSum() const;

    particles::ParticleSet<Dim> set_;
    particles::GatherBuffer gather_; ///< through which the particles' arrays are put in order
    std::ostream* log_;              ///< for the warnings of the step
    IisphFields<Dim> fields_;
    PairKernels<Dim> pairKernels_;
    WallExtrapolation walls_;
    std::vector<Vec> viscousVelocity_;
    particles::ParticleSet<Dim> goodSet_;
    std::size_t goodOwned_ = 0;
    double goodTime_ = 0.0;
    std::vector<Vec> goodViscousChange_;
    typename solvers::Outflow<Dim>::Totals goodRemoved_;
    std::unique_ptr<solvers::ImplicitViscosity<Dim>> implicitViscosity_; ///< when implicit
    typename solvers::ImplicitViscosity<Dim>::Result lastViscousSolve_;

    Kernel W_;
    particles::NeighbourSearch<Dim> search_;
    mutable bool wroteState_ = false; ///< write() was called: the next step lists again
    std::optional<particles::PeriodicDomain<Dim>> domain_;
    solvers::Outflow<Dim> outflow_; ///< the allowed region, what left it
    solvers::WallLeaks<Dim, Kernel> leaks_;
    PressureSolveSettings pressureSettings_;
    double jacobiBound_ = 1.0; ///< 2 / mu_max of the lattice (doc/theory.md §10.3)
    /// auto relaxation: this fraction of jacobiBound_ (the highest mode damped by 0.7 a sweep)
    static constexpr double jacobiMargin = 0.85;
    PressureSolveResult lastSolve_;
    /// The next solve is the run's first from the case's initial state (not a restart): it
    /// stops at a tenth of maxDensityError (pressureSolve.hpp, "The first solve").
    bool initialSolve_ = true;
    std::optional<PressureProjection<Dim>> projection_; ///< pressureSolver.freeSurface: false
    models::ViscosityModel viscosity_;                  ///< viscosity.model with its own keys
    Vec gravity_;
    double rho0_;
    double dx_;
    double h_;
    double viscousStepLimit_; ///< the explicit viscous terms' stable step [s]
    double sigma_ = 1.0;      ///< dx^d sum_lattice W (computeDensity.hpp)
    double courant_;
    double maxDeltaT_;
    std::optional<double> fixedDeltaT_;
    mutable std::string stepLimit_; ///< what set the last stableTimeStep(), for the log
    double time_ = 0.0;
    std::vector<io::RegionRange> regions_; ///< particleGen's regions, written with every state
    std::unique_ptr<postprocessing::FunctionObjects<Dim>> functions_; ///< system/sphDict functions
    std::optional<models::WallMotions<Dim>> motions_;       ///< moving walls with a motion law
    models::ShiftingModel shifting_ = models::NoShifting{}; ///< particleShifting
    models::ShiftScratch<Dim> shiftScratch_;
    void shiftParticles(double dt);
    std::vector<Vec> wallAcceleration_; ///< theirs, for Adami's pressure
    std::size_t fluidCount_ = 0;
    std::size_t particleCount_ = 0;
    std::unique_ptr<solvers::ParallelParticles<Dim>> parallel_; ///< -parallel
    long iterationsTotal_ = 0;
    StageTimes stageTimes_;
};

/// Builds the IISPH solver for a case: dimension and kernel from system/sphDict.
std::unique_ptr<solvers::StepSolver> createIisphSolver(const std::filesystem::path& caseDir,
                                                       const io::SphDict& sph, std::ostream& log,
                                                       const solvers::SetupMode& mode = {});

} // namespace sluice::iisph
