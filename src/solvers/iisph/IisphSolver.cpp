// SPDX-License-Identifier: Apache-2.0
#include "IisphSolver.hpp"

#include "core/Strings.hpp"
#include "io/TimeDirectories.hpp"
#include "kernels/LatticeStability.hpp"
#include "kernels/LatticeSum.hpp"
#include "models/viscosity/ViscosityModels.hpp"
#include "solvers/common/StageTimer.hpp"
#include "solvers/common/createFunctionObjects.hpp"
#include "solvers/common/createSolver.hpp"
#include "solvers/iisph/computeDensity.hpp"
#include "solvers/iisph/integration.hpp"
#include "solvers/iisph/nonPressureAcceleration.hpp"
#include "solvers/iisph/predictAdvection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <tuple>

namespace sluice::iisph {

namespace fs = std::filesystem;

template <int Dim, class Kernel>
IisphSolver<Dim, Kernel>::IisphSolver(solvers::CaseData<Dim> data, std::ostream& log)
    : set_(std::move(data.start.particles))
    , log_(&log)
    , W_(data.sph.kernel.smoothingLengthRatio * data.particleSpacing)
    , search_(W_.supportRadius(), solvers::periodicDomain<Dim>(data.sph),
              solvers::verletSkin<Dim>(data.sph, W_.supportRadius(), defaultSkin))
    , domain_(solvers::periodicDomain<Dim>(data.sph))
    , outflow_(set_, data.start.time, data.start.extras, W_.supportRadius(), domain_,
               data.restarted,
               data.checkOnly || !solvers::writesCaseFiles(data.parallel) ? std::filesystem::path()
                                                                          : data.caseDir)
    , leaks_(W_, data.particleSpacing)
    , viscosity_(solvers::createViscosity(data, W_))
    , gravity_(data.fluid.gravity.template head<Dim>())
    , rho0_(data.fluid.density)
    , dx_(data.particleSpacing)
    , h_(W_.h())
    , courant_(data.sph.time.courantNumber)
    , maxDeltaT_(data.sph.time.maxDeltaT)
    , fixedDeltaT_(data.sph.time.fixedDeltaT)
    , time_(data.start.time)
    , regions_(data.start.extras.regions) {
    initialSolve_ = !data.restarted;
    set_.shrinkToFit(); // a set made by add() holds up to twice its size
    const auto& sph = data.sph;
    refuseCombinations(sph);
    if (data.parallel) {
        parallel_ = std::make_unique<solvers::ParallelParticles<Dim>>(
            solvers::DecomposeSettings::read(data.caseDir), search_.radius(), domain_);
    }
    implicitViscosity_ = solvers::ImplicitViscosity<Dim>::fromDict(sph, data.start.extras,
                                                                   data.restarted, set_.size());
    shifting_ = models::createShifting(sph.section("particleShifting"));
    setUpPressureSolve(sph, log);
    viscousStepLimit_ = implicitViscosity_ ? std::numeric_limits<double>::max()
                                           : models::withViscosity(viscosity_, [&](const auto& v) {
                                                 return v.explicitStepLimit(h_);
                                             });

    const std::size_t n = set_.size();
    fields_.resize(n);
    fields_.pressureGradient = models::SymmetricPressureGradient::forLattice<Dim>(
        W_, dx_, data.sph.kernel.latticeCorrection);
    viscousVelocity_.assign(n, Vec::Zero());
    setIncompressibleMasses();
    sigma_ = latticeKernelSum() * std::pow(dx_, Dim);
    if (parallel_) {
        if (implicitViscosity_) {
            implicitViscosity_->runOnRanks(parallel_.get());
        }
        solvers::withWarmStart(implicitViscosity_.get(), set_.size(),
                               [&](auto&... warm) { parallel_->distribute(set_, warm...); });
        fields_.resize(set_.size());
        viscousVelocity_.assign(set_.size(), Vec::Zero());
    }
    countParticles();
    writeBanner(log, data);
    motions_ = models::WallMotions<Dim>::fromCase(data.caseDir / "system" / "particleDict",
                                                  data.start.extras.regions);
    functions_ = solvers::createFunctionObjects(
        data, W_, domain_, [this](std::size_t i, std::size_t b) { return pairAcceleration(i, b); });
    if (functions_) {
        functions_->setRemovedMass(outflow_.totals().mass);
    }
    if (functions_ && (!data.restarted || data.postProcess)) {
        // The start row: forces' pair term needs what a step leaves, the walls' pressure
        // (setIncompressibleMasses cleared it: the start row of a run gave half the fluid's
        // weight on the floor) and no-slip velocity, from this state and in its order, the
        // fluid's fields unchanged. The first step lists anew, as after a write.
        if (parallel_) {
            updateNeighbours(); // with the ghosts, and their pair kernels
        } else {
            search_.findNeighbours(set_.position, set_.kind);
            computePairKernels(set_, search_, W_, pairKernels_);
        }
        if (motions_) {
            motions_->acceleration(set_, time_, wallAcceleration_);
        }
        iisph::prepareWallExtrapolation(set_, search_, pairKernels_, gravity_, walls_,
                                        motions_ ? &wallAcceleration_ : nullptr);
        iisph::extrapolateWallPressure(set_, search_, pairKernels_, walls_, set_.pressure);
        rankExchange().refresh(set_.pressure);
        computeNonPressureAcceleration();
        wroteState_ = true;
        executeFunctions(true); // the start time's row
    }
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::countParticles() {
    std::tie(particleCount_, fluidCount_) =
        solvers::runParticleCounts(parallel_.get(), set_, ownedCount());
}

template <int Dim, class Kernel>
RankExchange<Dim> IisphSolver<Dim, Kernel>::rankExchange() const {
    RankExchange<Dim> x;
    if (!parallel_) {
        return x;
    }
    const solvers::ParallelParticles<Dim>* p = parallel_.get();
    x.owned = p->owned();
    x.refreshScalars = [p](std::vector<double>& v) { p->refresh(v); };
    x.refreshVectors = [p](std::vector<Vec>& v) { p->refresh(v); };
    x.sum = [p](double value) { return p->communicator().sum(value); };
    return x;
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::executeFunctions(bool force) {
    solvers::executeRunFunctions(parallel_.get(), *functions_, time_, set_, force);
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::writeState(const fs::path& caseDir, double time,
                                          const particles::ParticleSet<Dim>& set, std::size_t owned,
                                          const io::Extras& extras) const {
    solvers::writeRunState(parallel_.get(), caseDir, time, set, owned, dx_, extras);
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::refuseCombinations(const io::SphDict& sph) {
    const auto& tc = sph.tensileCorrection;
    if (tc.stabilityNegativeFactor > 0.0 || tc.stabilityPositiveFactor > 0.0) {
        solvers::failAtKey(sph, "tensileCorrection", "stabilityNegativeFactor",
                           "IISPH has no tensile correction (seed, Eq. 3-13); remove "
                           "tensileCorrection or set both factors to 0");
    }
    solvers::warnUnusedSections(sph, {"equationOfState", "densityDiffusion", "tensileCorrection"},
                                "iisph");
    if (sph.integrator.type == "arkode") {
        solvers::failAtKey(sph, "integrator", "type",
                           "IISPH cannot use arkode: its pressure solve is a projection inside "
                           "the step, not a right-hand side an ODE integrator can call; use "
                           "symplecticEuler");
    }
    const std::string wallType = sph.boundaryType.value_or("adami");
    if (wallType != "adami") {
        throw core::InputError(sph.file, sph.boundaryLine, "boundary.type",
                               "unknown boundary type '" + wallType +
                                   "' for iisph; valid boundary types: adami");
    }
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::setUpPressureSolve(const io::SphDict& sph, std::ostream& log) {
    // The relaxation: the user's, or the largest the Jacobi sweep takes on this lattice with a
    // margin (doc/theory.md §10.3), at most Ihmsen et al.'s 0.5.
    const double scale =
        models::SymmetricPressureGradient::forLattice<Dim>(W_, dx_, sph.kernel.latticeCorrection)
            .latticeScale;
    jacobiBound_ = 2.0 / kernels::latticeJacobiSpectralRadius<Dim>(W_, dx_, scale);
    const double relaxation =
        sph.pressureSolver.relaxation.value_or(std::min(0.5, jacobiMargin * jacobiBound_));
    if (sph.pressureSolver.relaxation && relaxation >= jacobiBound_ &&
        sph.pressureSolver.freeSurface) {
        log << "Warning: " << sph.file << ": pressureSolver.relaxation "
            << core::formatNumber(relaxation)
            << " is at or above the largest with which the Jacobi sweep converges on this lattice, "
            << core::formatNumber(jacobiBound_)
            << " (doc/theory.md §10.3); the solver halves it when a solve diverges\n";
    }
    pressureSettings_ = {relaxation,
                         sph.pressureSolver.maxDensityError,
                         sph.pressureSolver.minIterations,
                         sph.pressureSolver.maxIterations,
                         sph.pressureSolver.warmStart,
                         sph.pressureSolver.chebyshev};
    if (!sph.pressureSolver.freeSurface) {
        const bool periodic =
            domain_ && std::all_of(domain_->periodic.begin(), domain_->periodic.end(),
                                   [](bool p) { return p; });
        const bool walls = std::any_of(set_.kind.begin(), set_.kind.end(), [](auto k) {
            return static_cast<particles::Kind>(k) != particles::Kind::fluid;
        });
        if (!periodic || walls) {
            solvers::failAtKey(sph, "pressureSolver", "freeSurface",
                               std::string("freeSurface: false needs a domain periodic in every "
                                           "direction and no wall particles (found ") +
                                   (periodic ? "wall particles"
                                             : "a domain not periodic in "
                                               "every direction") +
                                   "); remove the key for a case with a free surface or walls");
        }
        projection_.emplace(sph.pressureSolver.relativeTolerance, sph.pressureSolver.maxIterations,
                            h_, parallel_ ? &parallel_->communicator() : nullptr);
        // The shift's C Ma when the velocity CFL sets the step (Ma = courantNumber / 2).
        const double shift =
            std::visit([](const auto& s) { return s.coefficient(); }, shifting_) * courant_ / 2.0;
        if (shift < models::SunParticleShifting::largestStableMach) {
            log << "Warning: " << sph.file
                << ": pressureSolver.freeSurface: false has needed particle shifting at its cap "
                   "(coefficient x courantNumber / 2 = 0.1, here "
                << core::formatNumber(shift)
                << "): with half of it the Taylor-Green vortex blew up at t = 0.13 L/U "
                   "(tutorials/iisph/taylorGreen2D has the settings)\n";
        }
    }
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::setIncompressibleMasses() {
    // Incompressible particles all carry the same mass rho0 dx^d (a case generated with a
    // hydrostatic density for WCSPH has slightly heavier deep particles, which the pressure
    // solve would push apart). Walls take rho0 in the pressure force.
    const double mass = rho0_ * std::pow(dx_, Dim);
    for (std::size_t i = 0; i < set_.size(); ++i) {
        set_.mass[i] = mass;
        if (set_.kindOf(i) != particles::Kind::fluid) {
            set_.density[i] = rho0_;
            set_.pressure[i] = 0.0;
        }
    }
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::writeBanner(std::ostream& log,
                                           const solvers::CaseData<Dim>& data) const {
    const auto& sph = data.sph;
    const std::size_t n = particleCount_;
    const double mass = rho0_ * std::pow(dx_, Dim);
    log << "IISPH, " << Dim << "D: " << fluidCount_ << " fluid and " << n - fluidCount_
        << " wall particles (adami walls), dx = " << core::formatNumber(dx_) << " m\n"
        << "  particle mass rho0 dx^d = " << core::formatNumber(mass)
        << " kg, lattice kernel sum dx^d sum W = " << core::formatNumber(sigma_) << "\n"
        << "  kernel " << Kernel::name << ", h = " << core::formatNumber(h_)
        << " m, support radius " << core::formatNumber(W_.supportRadius())
        << " m, pressure gradient lattice scale "
        << core::formatNumber(fields_.pressureGradient.latticeScale)
        << (sph.kernel.latticeCorrection ? " (latticeCorrection)" : " (none)") << "\n"
        << (projection_
                ? "  pressure solve: no free surface, GMRES on a compact Laplacian to a relative "
                  "residual of " +
                      core::formatNumber(sph.pressureSolver.relativeTolerance) + ", at most " +
                      std::to_string(pressureSettings_.maxIterations) + " iterations\n"
                : "  pressure solve: relaxation " +
                      core::formatNumber(pressureSettings_.relaxation) +
                      (sph.pressureSolver.relaxation
                           ? std::string()
                           : " (auto: the sweep converges on the lattice below " +
                                 core::formatNumber(jacobiBound_) + ")") +
                      ", warm start " + core::formatNumber(pressureSettings_.warmStart) +
                      (pressureSettings_.chebyshev > 0.0
                           ? ", Chebyshev rho " + core::formatNumber(pressureSettings_.chebyshev)
                           : std::string()) +
                      ", maxDensityError " + core::formatNumber(pressureSettings_.maxDensityError) +
                      ", iterations " + std::to_string(pressureSettings_.minIterations) + " to " +
                      std::to_string(pressureSettings_.maxIterations) + "\n")
        << "  viscosity "
        << models::withViscosity(viscosity_, [](const auto& v) { return v.describe(); }) << ", "
        << sph.viscosity.solution << ", time step " << core::formatNumber(courant_)
        << " h / max|v|, at most " << core::formatNumber(maxDeltaT_) << " s\n";
    log << "  " << outflow_.describe() << "\n";
    if (parallel_) {
        log << "  parallel: " << parallel_->describe() << "\n";
    }
    if (data.restarted) {
        log << "  restarted from " << data.startFile.string()
            << " at t = " << core::formatNumber(time_) << " s\n";
    }
}

template <int Dim, class Kernel>
double IisphSolver<Dim, Kernel>::latticeKernelSum() const {
    return kernels::latticeSum<Dim>(W_.supportRadius(), dx_,
                                    [&](int, int n) { return W_.W(dx_ * std::sqrt(double(n))); });
}

template <int Dim, class Kernel>
std::vector<solvers::TimeStepCriterion> IisphSolver<Dim, Kernel>::timeStepCriteria() const {
    double maxSpeed2 = 0.0;
    const auto n = static_cast<std::ptrdiff_t>(set_.size());
#pragma omp parallel for schedule(static) reduction(max : maxSpeed2)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (set_.kindOf(i) == particles::Kind::fluid) {
            maxSpeed2 = std::max(maxSpeed2, set_.velocity[i].squaredNorm());
        }
    }
    // doc/theory.md §8.5: the velocity CFL, the explicit-viscous limit, maxDeltaT.
    if (parallel_) {
        maxSpeed2 = parallel_->communicator().max(maxSpeed2);
    }
    const double velocity =
        maxSpeed2 > 0.0 ? courant_ * h_ / std::sqrt(maxSpeed2) : std::numeric_limits<double>::max();
    return {{"velocity", velocity, "courantNumber h / max|v|"},
            {"viscous", viscousStepLimit_, "0.125 h^2 / (nu stiffness) of explicit viscosity"},
            {"maxDeltaT", maxDeltaT_, "time.maxDeltaT"}};
}

template <int Dim, class Kernel>
std::string IisphSolver<Dim, Kernel>::timeStepLimit() const {
    return stepLimit_;
}

template <int Dim, class Kernel>
double IisphSolver<Dim, Kernel>::stableTimeStep() const {
    if (fixedDeltaT_) {
        stepLimit_ = "fixedDeltaT";
        return *fixedDeltaT_;
    }
    const auto criteria = timeStepCriteria();
    const auto& limit = solvers::limitingCriterion(criteria);
    stepLimit_ = limit.name;
    return limit.value;
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::advance(double dt, double newTime) {
    updateNeighbours();
    computeDensity();
    computeNonPressureAcceleration();
    predictAdvection(dt);
    pressureSolve(dt);
    integration(dt);
    time_ = newTime;
    removeEscapedParticles();
    if (functions_) {
        executeFunctions();
    }
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::removeEscapedParticles() {
    if (parallel_) {
        bool removed = false;
        solvers::withWarmStart(implicitViscosity_.get(), set_.size(), [&](auto&... warm) {
            removed = parallel_->removeEscaped(outflow_, set_, time_, warm...);
        });
        if (removed) {
            if (functions_) {
                functions_->setRemovedMass(outflow_.totals().mass);
            }
            wroteState_ = true; // the ghosts went with them: list again, and the leak check
            updateNeighbours();
        }
        return;
    }
    const auto kept = outflow_.remove(set_, time_);
    if (!kept) {
        return;
    }
    set_.keep(*kept, gather_);
    if (implicitViscosity_) {
        implicitViscosity_->keep(*kept, gather_);
    }
    fields_.resize(set_.size());
    viscousVelocity_.resize(set_.size(), Vec::Zero());
    fluidCount_ = solvers::fluidCount(set_);
    if (functions_) {
        functions_->setRemovedMass(outflow_.totals().mass);
    }
    // The lists of the leak check and of the next step are of the kept particles.
    wroteState_ = true;
    updateNeighbours();
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::updateNeighbours() {
    const solvers::StageTimer timer(stageTimes_.neighbours);
    // The lists hold until a particle has moved half the skin (NeighbourSearch.hpp), or the
    // state was written: a restart from it lists again, so the run lists again too. Otherwise
    // keep the particles in cell order (the pressures, the warm start, move with them), then
    // list the neighbours. Their kernels are evaluated once per step (PairKernels.hpp).
    const bool hold = !wroteState_ && search_.listsHold(set_.position);
    if (parallel_ && parallel_->communicator().any(!hold)) {
        // The owned particles to their ranks, in cell order there, then the ghosts after them:
        // only the owned particles get lists (doc/parallel.md).
        wroteState_ = false;
        solvers::withWarmStart(implicitViscosity_.get(), set_.size(),
                               [&](auto&... warm) { parallel_->migrate(set_, warm...); });
        search_.build(set_.position);
        set_.reorder(search_.cellOrder(), gather_);
        if (implicitViscosity_) {
            implicitViscosity_->reorder(search_.cellOrder(), gather_);
        }
        solvers::withWarmStart(implicitViscosity_.get(), set_.size(),
                               [&](auto&... warm) { parallel_->appendGhosts(set_, warm...); });
        search_.findNeighbours(set_.position, set_.kind, parallel_->owned());
        fields_.resize(set_.size());
        viscousVelocity_.resize(set_.size(), Vec::Zero());
        countParticles();
    } else if (!parallel_ && !hold) {
        wroteState_ = false;
        search_.build(set_.position);
        set_.reorder(search_.cellOrder(), gather_);
        if (implicitViscosity_) {
            implicitViscosity_->reorder(search_.cellOrder(), gather_);
        }
        search_.adoptCellOrder();
        search_.listNeighbours(set_.position, set_.kind);
    }
    computePairKernels(set_, search_, W_, pairKernels_);
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::computeDensity() {
    const solvers::StageTimer timer(stageTimes_.density);
    iisph::computeDensity(set_, search_, W_, sigma_);
    rankExchange().refresh(set_.density);
    // The wall weights' sums and gravity terms, which need this density.
    if (motions_) {
        motions_->acceleration(set_, time_, wallAcceleration_);
    }
    iisph::prepareWallExtrapolation(set_, search_, pairKernels_, gravity_, walls_,
                                    motions_ ? &wallAcceleration_ : nullptr);
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::computeNonPressureAcceleration() {
    const solvers::StageTimer timer(stageTimes_.advection);
    // Implicit viscosity is not a force of this stage: solveViscosity applies it, with the rows
    // this pair loop forms. The walls' no-slip velocity is formed here either way. The loop forms
    // the particle shift's sums too (shiftParticles moves by them). No particle moves until the
    // drift, and the density stays the one of computeDensity.
    using Walls = typename solvers::ImplicitViscosity<Dim>::WallVelocity;
    std::visit([&](const auto& shifting) { shifting.prepare(set_, W_, dx_, shiftScratch_); },
               shifting_);
    if (implicitViscosity_) {
        implicitViscosity_->prepareRows(set_, search_, W_, Walls::mirrored, viscousVelocity_);
    }
    std::visit(
        [&](const auto& shifting) {
            solvers::withViscousTerms<Dim>(
                viscosity_, implicitViscosity_.get(), set_,
                [&](const auto& viscosity, const auto& rows) {
                    iisph::nonPressureAcceleration(
                        set_, search_, pairKernels_, walls_, W_, viscosity, shifting, shiftScratch_,
                        rows, gravity_, viscousVelocity_, fields_.advectedVelocity, rankExchange());
                });
        },
        shifting_);
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::predictAdvection(double dt) {
    const solvers::StageTimer timer(stageTimes_.advection);
    iisph::predictAdvection(set_, search_, pairKernels_, dt, sigma_, rho0_, !projection_, fields_);
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::pressureSolve(double dt) {
    const solvers::StageTimer timer(stageTimes_.pressure);
    if (projection_) {
        lastSolve_ = projection_->solve(set_, search_, pairKernels_, dt, sigma_, rho0_, fields_,
                                        rankExchange());
        iterationsTotal_ += lastSolve_.iterations;
        return;
    }
    auto settings = pressureSettings_;
    if (initialSolve_) {
        settings.maxDensityError *= iisph::initialSolveTolerance;
        initialSolve_ = false;
    }
    lastSolve_ = iisph::pressureSolve(set_, search_, pairKernels_, walls_, dt, sigma_, rho0_,
                                      fluidCount_, settings, fields_, rankExchange());
    if (lastSolve_.relaxation < pressureSettings_.relaxation) {
        *log_ << "Warning: t = " << core::formatNumber(time_)
              << " s: the pressure solve diverged with relaxation "
              << core::formatNumber(pressureSettings_.relaxation) << "; going on with "
              << core::formatNumber(lastSolve_.relaxation) << "\n";
        pressureSettings_.relaxation = lastSolve_.relaxation;
    }
    iterationsTotal_ += lastSolve_.iterations;
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::integration(double dt) {
    {
        const solvers::StageTimer timer(stageTimes_.integration);
        iisph::updateVelocity(set_, search_, pairKernels_, walls_, dt, fields_, rankExchange());
    }
    if (implicitViscosity_) {
        solveViscosity(dt);
    }
    if (models::shifts(shifting_)) {
        shiftParticles(dt);
    }
    const solvers::StageTimer timer(stageTimes_.integration);
    if (motions_) {
        motions_->setStepVelocity(set_, time_, dt); // the exact displacement of the step
    }
    sluice::integration::drift(set_, dt, domain_);
    if (motions_) {
        motions_->setVelocity(set_, time_ + dt);
    }
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::shiftParticles(double dt) {
    const solvers::StageTimer timer(stageTimes_.integration);
    // No sound speed: the shift's Mach number is the step's reach, U_max dt / (2h).
    double maxSpeed =
        solvers::fluidReport(set_, rho0_, solvers::DensityError::absolute, ownedCount()).maxSpeed;
    if (parallel_) {
        maxSpeed = parallel_->communicator().max(maxSpeed);
    }
    // The shifts of the sums computeNonPressureAcceleration formed at these positions.
    std::visit(
        [&](const auto& s) {
            s.move(set_, search_, W_, dx_, maxSpeed * dt / (2.0 * h_), shiftScratch_);
        },
        shifting_);
    rankExchange().refresh(set_.position); // a ghost's own sums lack the neighbours beyond it
}

template <int Dim, class Kernel>
typename postprocessing::Physics<Dim>::PairAcceleration
IisphSolver<Dim, Kernel>::pairAcceleration(std::size_t i, std::size_t b) const {
    // The pressure term of the step's last pressures (pressureAcceleration.hpp) and the viscous
    // term of the viscosity model with the walls' no-slip velocity of the step.
    const Vec rib = search_.separation(set_.position[i], set_.position[b]);
    const double r2 = rib.squaredNorm();
    const Vec gradW = W_.F(std::sqrt(r2)) * rib;
    const double rhoi = set_.density[i];
    const double rhob = set_.density[b];
    typename postprocessing::Physics<Dim>::PairAcceleration p;
    p.pressure = iisph::pressurePair(fields_.pressureGradient, set_.mass[b],
                                     set_.pressure[i] / (rhoi * rhoi),
                                     set_.pressure[b] / (rhob * rhob), gradW);
    p.viscous = models::withViscosity(viscosity_, [&](const auto& viscosity) -> Vec {
        return viscosity.pair(set_.mass[b], rhoi, rhob, rib, r2,
                              Vec(set_.velocity[i] - viscousVelocity_[b]), gradW);
    });
    return p;
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::solveViscosity(double dt) {
    const solvers::StageTimer timer(stageTimes_.viscosity);
    // Eq. 3-22 after the pressure update, with the rows computeNonPressureAcceleration formed;
    // the Adami walls mirror the solution inside the solve.
    lastViscousSolve_ =
        solvers::solveFormedRows(*implicitViscosity_, viscosity_, set_, search_,
                                 solvers::ImplicitViscosity<Dim>::WallVelocity::mirrored, dt);
}

template <int Dim, class Kernel>
solvers::StepReport IisphSolver<Dim, Kernel>::report() const {
    auto r = solvers::fluidReport(set_, rho0_, solvers::DensityError::compression, ownedCount());
    if (parallel_) {
        r = parallel_->combine(r, solvers::fluidCount(set_, ownedCount()));
    }
    char extra[96];
    std::snprintf(extra, sizeof extra, "  pressureIterations = %d  solverDensityError = %.2g %%",
                  lastSolve_.iterations, 100.0 * lastSolve_.densityError);
    r.extra = extra;
    if (parallel_) {
        r.extra += parallel_->logFields();
    }
    if (!lastSolve_.converged) {
        r.warnings.push_back({"pressure solve not converged",
                              "the pressure solve stopped after " +
                                  std::to_string(lastSolve_.iterations) +
                                  " iterations (pressureSolver.maxIterations) at density error " +
                                  core::formatNumber(100.0 * lastSolve_.densityError) + " %"});
    }
    if (implicitViscosity_) {
        std::snprintf(extra, sizeof extra, "  viscousIterations = %d  viscousResidual = %.2g",
                      lastViscousSolve_.iterations, lastViscousSolve_.residual);
        r.extra += extra;
        solvers::addViscousSolveWarning(lastViscousSolve_, r);
    }
    solvers::addOutflow(outflow_, r);
    return r;
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::write(const fs::path& caseDir) const {
    wroteState_ = true;
    writeState(caseDir, time_, set_, ownedCount(),
               extras(set_, ownedCount(),
                      implicitViscosity_ ? implicitViscosity_->lastChange() : std::vector<Vec>{},
                      outflow_.totals()));
}

template <int Dim, class Kernel>
io::Extras
IisphSolver<Dim, Kernel>::extras(const particles::ParticleSet<Dim>& set, std::size_t count,
                                 const std::vector<Vec>& change,
                                 const typename solvers::Outflow<Dim>::Totals& removed) const {
    io::Extras e;
    e.fieldValues["smoothingLength"] = h_; // for ParaView's SPH filters, with the kernel's name
    e.fieldStrings["kernel"] = Kernel::name;
    e.regions = regions_;
    outflow_.addTo(e, removed);
    if (implicitViscosity_ && change.size() == set.size()) {
        e.arrays.push_back(solvers::ImplicitViscosity<Dim>::toExtraArray(change, count));
    }
    return e;
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::keepGoodState() {
    goodSet_ = set_;
    goodOwned_ = ownedCount();
    goodTime_ = time_;
    if (implicitViscosity_) {
        goodViscousChange_ = implicitViscosity_->lastChange();
    }
    goodRemoved_ = outflow_.totals();
}

template <int Dim, class Kernel>
void IisphSolver<Dim, Kernel>::writeGoodState(const fs::path& caseDir) const {
    writeState(caseDir, goodTime_, goodSet_, goodOwned_,
               extras(goodSet_, goodOwned_, goodViscousChange_, goodRemoved_));
}

std::unique_ptr<solvers::StepSolver> createIisphSolver(const fs::path& caseDir,
                                                       const io::SphDict& sph, std::ostream& log,
                                                       const solvers::SetupMode& mode) {
    return solvers::createSolver<IisphSolver>(caseDir, sph, log, mode);
}

// The kernels that tests and benchmarks construct this class with directly; createSolver above
// instantiates it for every kernel of kernels::KernelCatalogue.
template class IisphSolver<2, kernels::CubicSpline<2>>;
template class IisphSolver<2, kernels::WendlandC2<2>>;
template class IisphSolver<2, kernels::QuinticSpline<2>>;
template class IisphSolver<3, kernels::CubicSpline<3>>;
template class IisphSolver<3, kernels::WendlandC2<3>>;
template class IisphSolver<3, kernels::QuinticSpline<3>>;

} // namespace sluice::iisph
