// SPDX-License-Identifier: Apache-2.0
#include "WcsphSolver.hpp"

#include "core/Dictionary.hpp"
#include "core/Log.hpp"
#include "io/TimeDirectories.hpp"
#include "kernels/LatticeStability.hpp"
#include "models/boundary/WallTreatments.hpp"
#include "models/corrections/DensityDiffusion.hpp"
#include "models/viscosity/ViscosityModels.hpp"
#include "solvers/common/StageTimer.hpp"
#include "solvers/common/createFunctionObjects.hpp"
#include "solvers/common/createSolver.hpp"
#include "solvers/wcsph/computeAcceleration.hpp"
#include "solvers/wcsph/computeDensityRate.hpp"

#include <chrono>
#include <cstdio>
#include <ostream>
#include <tuple>

namespace sluice::wcsph {

namespace fs = std::filesystem;

template <int Dim, class Kernel>
WcsphSolver<Dim, Kernel>::WcsphSolver(solvers::CaseData<Dim> data, std::ostream& log)
    : set_(std::move(data.start.particles))
    , W_(data.sph.kernel.smoothingLengthRatio * data.particleSpacing)
    , search_(W_.supportRadius(), solvers::periodicDomain<Dim>(data.sph),
              solvers::verletSkin<Dim>(data.sph, W_.supportRadius(), defaultSkin))
    , domain_(solvers::periodicDomain<Dim>(data.sph))
    , eos_(data.fluid.density, data.soundSpeed, data.sph.equationOfState.pressureDegree,
           data.sph.equationOfState.backgroundPressure)
    , tensile_(data.sph.tensileCorrection.stabilityDegree,
               data.sph.tensileCorrection.stabilityPositiveFactor,
               data.sph.tensileCorrection.stabilityNegativeFactor, W_.W(data.particleSpacing))
    , pressureGradient_(models::SymmetricPressureGradient::forLattice<Dim>(
          W_, data.particleSpacing, data.sph.kernel.latticeCorrection))
    , scheme_(data.sph.integrator.type == "symplecticEuler" ? integration::Scheme::symplecticEuler
                                                            : integration::Scheme::leapfrog)
    , viscosity_(solvers::createViscosity(data, W_))
    , diffusionModel_(data.sph.densityDiffusion.model)
    , gravity_(data.fluid.gravity.template head<Dim>())
    , outflow_(set_, data.start.time, data.start.extras, W_.supportRadius(), domain_,
               data.restarted,
               data.checkOnly || !solvers::writesCaseFiles(data.parallel) ? std::filesystem::path()
                                                                          : data.caseDir)
    , leaks_(W_, data.particleSpacing)
    , dx_(data.particleSpacing)
    , h_(W_.h())
    , eta2_(data.sph.viscosity.minimumDistanceFactor * data.particleSpacing * data.particleSpacing)
    , delta_(data.sph.densityDiffusion.delta)
    , courant_(data.sph.time.courantNumber)
    , maxDeltaT_(data.sph.time.maxDeltaT)
    , fixedDeltaT_(data.sph.time.fixedDeltaT)
    , time_(data.start.time)
    , regions_(data.start.extras.regions) {
    set_.shrinkToFit(); // a set made by add() holds up to twice its size
    const auto& sph = data.sph;
    refuseCombinations(sph);
    latticeStability_ = latticeStability(); // of the whole case, before it is distributed
    if (data.parallel) {
        // ARKODE lists no skin (each stage searches again): its ghosts still reach the default
        // skin beyond the support, which the stages of a step may use up to its half.
        const double halo = sph.integrator.type == "arkode"
                                ? W_.supportRadius() * (1.0 + defaultSkin)
                                : search_.radius();
        parallel_ = std::make_unique<solvers::ParallelParticles<Dim>>(
            solvers::DecomposeSettings::read(data.caseDir), halo, domain_);
    }
    shifting_ = models::createShifting(sph.section("particleShifting"));
    if (sph.integrator.type == "arkode") {
        createArkode(data);
    }
    implicitViscosity_ = solvers::ImplicitViscosity<Dim>::fromDict(sph, data.start.extras,
                                                                   data.restarted, set_.size());
    createWalls(data);
    viscousStepLimit_ = implicitViscosity_ ? std::numeric_limits<double>::max()
                                           : models::withViscosity(viscosity_, [&](const auto& v) {
                                                 return v.explicitStepLimit(h_);
                                             });
    startArrays(data);
    if (parallel_) {
        if (implicitViscosity_) {
            implicitViscosity_->runOnRanks(parallel_.get());
        }
        solvers::withWarmStart(implicitViscosity_.get(), set_.size(), [&](auto&... warm) {
            parallel_->distribute(set_, acceleration_, densityRate_, warm...);
        });
    }
    const std::size_t n = set_.size();
    viscousVelocity_.assign(n, Vec::Zero());
    pOverRho2_.assign(n, 0.0);
    tensileR_.assign(tensile_.enabled() ? n : 0, 0.0); // only read when the correction is on
    countParticles();
    startAcceleration(data);
    writeBanner(log, data);
    functions_ = solvers::createFunctionObjects(
        data, W_, domain_, [this](std::size_t a, std::size_t b) { return pairAcceleration(a, b); });
    if (functions_) {
        functions_->setRemovedMass(outflow_.totals().mass);
    }
    if (functions_ && (!data.restarted || data.postProcess)) {
        executeFunctions(true); // the start time's row
    }
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::refuseCombinations(const io::SphDict& sph) {
    solvers::warnUnusedSections(sph, {"pressureSolver"}, "wcsph");
    if (sph.integrator.type == "arkode" && sph.viscosity.solution == "implicit") {
        solvers::failAtKey(sph, "viscosity", "solution",
                           "implicit viscosity cannot be combined with integrator arkode: an "
                           "explicit Runge-Kutta table needs the viscous force in its right-hand "
                           "side; use solution: explicit, or integrator leapfrog");
    }
    if (sph.particleShifting.model == "sun" && sph.integrator.type == "arkode") {
        solvers::failAtKey(sph, "particleShifting", "model",
                           "particle shifting moves particles between steps, which ARKODE's "
                           "error control would count as error; use integrator leapfrog or "
                           "symplecticEuler with it");
    }
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::countParticles() {
    std::tie(particleCount_, fluidCount_) =
        solvers::runParticleCounts(parallel_.get(), set_, ownedCount());
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::createWalls(const solvers::CaseData<Dim>& data) {
    const auto& sph = data.sph;
    wallType_ = sph.boundaryType.value_or("adami");
    using Walls = models::WallTreatmentCatalogue<Dim, Kernel>;
    if (!Walls::contains(wallType_)) {
        throw core::InputError(sph.file, sph.boundaryLine, "boundary.type",
                               Walls::unknownNameMessage("boundary type", wallType_));
    }
    walls_ = Walls::template create<models::WallTreatment<Dim, Kernel>>(wallType_);
    motions_ = models::WallMotions<Dim>::fromCase(data.caseDir / "system" / "particleDict",
                                                  data.start.extras.regions);
    mirroredWalls_ = wallType_ == "adami";
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::createArkode(const solvers::CaseData<Dim>& data) {
    const auto& in = data.sph.integrator;
    arkodeSettings_ = {in.arkodeMethod, in.arkodeAdaptive, in.relativeTolerance,
                       in.absoluteTolerance};
    try {
        createArkodeIntegrator();
    } catch (const std::invalid_argument& e) {
        const auto arkode = data.sph.section("integrator").subDictOrEmpty("arkode");
        const bool embedding = std::string(e.what()).find("embedded") != std::string::npos;
        arkode.failWith(embedding ? "adaptive" : "method", e.what());
    }
    const auto next = data.start.extras.fieldValues.find("arkodeNextStep");
    if (data.restarted && next != data.start.extras.fieldValues.end()) {
        arkodeNextStep_ = next->second;
    }
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::createArkodeIntegrator() {
    if (parallel_) {
        const solvers::ParallelParticles<Dim>* p = parallel_.get();
        arkodeRanks_.owned = [p] { return p->owned(); };
        arkodeRanks_.sum = [p](double x) { return p->communicator().sum(x); };
        arkodeRanks_.max = [p](double x) { return p->communicator().max(x); };
    }
    arkode_ = std::make_unique<integration::ArkodeIntegrator<Dim>>(
        arkodeSettings_, set_.size(),
        [this](double t, auto& y, auto& rates) { stageRates(t, y, rates); },
        parallel_ ? &arkodeRanks_ : nullptr);
}

template <int Dim, class Kernel>
bool WcsphSolver<Dim, Kernel>::continues(const solvers::CaseData<Dim>& data) {
    const auto* a = data.start.extras.array("acceleration");
    const auto* r = data.start.extras.array("densityRate");
    return data.restarted && a && r && a->components == 3 &&
           data.start.extras.fieldValues.count("maxViscousRate") != 0;
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::startArrays(const solvers::CaseData<Dim>& data) {
    const std::size_t n = set_.size();
    acceleration_.assign(n, Vec::Zero());
    densityRate_.assign(n, 0.0);
    if (!continues(data)) {
        return;
    }
    // Continue from the acceleration the last step left, bit for bit.
    const auto& a = *data.start.extras.array("acceleration");
    const auto& r = *data.start.extras.array("densityRate");
    for (std::size_t i = 0; i < n; ++i) {
        for (int k = 0; k < Dim; ++k) {
            acceleration_[i][k] = a.values[3 * i + static_cast<std::size_t>(k)];
        }
        densityRate_[i] = r.values[i];
    }
    maxViscousRate_ = data.start.extras.fieldValues.at("maxViscousRate");
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::startAcceleration(const solvers::CaseData<Dim>& data) {
    if (continues(data)) {
        // The acceleration is the file's (startArrays). The particles are in the order of the
        // run's last listing; the run that wrote them listed again (and reordered) in its next
        // step, after the drift, and so does the first step here: the lists made now keep the
        // order. A parallel run's particles have been distributed: it lists them with ghosts.
        if (parallel_) {
            updateNeighbours();
        } else {
            const solvers::StageTimer timer(stageTimes_.neighbours);
            search_.findNeighbours(set_.position, set_.kind);
        }
        wroteState_ = true;
        if (data.postProcess) {
            // The pair term of forces needs the caches a step's acceleration leaves (P / rho^2,
            // R_a, the walls' pressure and velocity): formed from this state, in its order.
            computeFluidPressure();
            updateWalls(time_, 0.0);
            computeAcceleration();
        }
        return;
    }
    updateNeighbours(); // the lists the first density update needs
    computeFluidPressure();
    updateWalls(time_, 0.0);
    computeAcceleration();
}

template <int Dim, class Kernel>
std::string WcsphSolver<Dim, Kernel>::latticeStability() const {
    // doc/theory.md §5.5 at the largest pressure of the case at rest: the background pressure
    // plus the hydrostatic pressure rho0 |g| H under the fluid's height H along gravity.
    const double P = eos_.backgroundPressure() + eos_.restDensity() * gravity_.norm() *
                                                     solvers::fluidHeight(set_, gravity_, dx_);
    const auto mode = kernels::latticeInstability<Dim>(
        W_, dx_, P, eos_.restDensity(), eos_.soundSpeed(), pressureGradient_.latticeScale);
    std::string text =
        "lattice stability (doc/theory.md §5.5) at P = " + core::formatNumber(P) + " Pa: ";
    if (mode.growthRate <= 0.0) {
        return text + "stable";
    }
    std::string k;
    for (int d = 0; d < Dim; ++d) {
        k += (d ? ", " : "") + core::formatNumber(mode.wavevector[d] * dx_ / M_PI);
    }
    return text + "a lattice mode grows at " + core::formatNumber(mode.growthRate) +
           " /s (k dx / pi = (" + k + ")); a case at rest may not stay at rest";
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::writeBanner(std::ostream& log,
                                           const solvers::CaseData<Dim>& data) const {
    const auto& sph = data.sph;
    log << "WCSPH, " << Dim << "D: " << fluidCount_ << " fluid and " << particleCount_ - fluidCount_
        << " wall particles, dx = " << core::formatNumber(dx_) << " m\n"
        << "  kernel " << Kernel::name << ", h = " << core::formatNumber(h_)
        << " m, support radius " << core::formatNumber(W_.supportRadius())
        << " m, pressure gradient lattice scale "
        << core::formatNumber(pressureGradient_.latticeScale)
        << (sph.kernel.latticeCorrection ? " (latticeCorrection)" : " (none)") << "\n"
        << "  " << latticeStability_ << "\n"
        << "  soundSpeed c0 = " << core::formatNumber(eos_.soundSpeed()) << " m/s ("
        << data.soundSpeedReason << ")\n"
        << "  equation of state: Tait, gamma = " << core::formatNumber(eos_.pressureDegree())
        << ", backgroundPressure = " << core::formatNumber(eos_.backgroundPressure()) << " Pa\n"
        << "  viscosity "
        << models::withViscosity(viscosity_, [](const auto& v) { return v.describe(); }) << ", "
        << sph.viscosity.solution << ", density diffusion " << diffusionModel_
        << " (delta = " << core::formatNumber(delta_) << "), walls " << wallType_
        << ", tensile correction " << (tensile_.enabled() ? "on" : "off") << ", integrator "
        << sph.integrator.type;
    if (arkode_) {
        log << " (" << arkode_->method() << ", order " << arkode_->order() << ", "
            << (arkode_->adaptive() ? "adaptive: relativeTolerance " +
                                          core::formatNumber(sph.integrator.relativeTolerance) +
                                          ", absoluteTolerance " +
                                          core::formatNumber(sph.integrator.absoluteTolerance)
                                    : std::string("fixed step"))
            << ")";
    }
    log << "\n";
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
double WcsphSolver<Dim, Kernel>::stableTimeStep() const {
    const double stable = physicalStableStep();
    // Adaptive ARKODE: the step its error control proposes, the stable step as a cap.
    if (arkode_ && arkode_->adaptive() && arkodeNextStep_ > 0.0 && !fixedDeltaT_ &&
        arkodeNextStep_ < stable) {
        stepLimit_ = "arkodeErrorControl";
        return arkodeNextStep_;
    }
    return stable;
}

template <int Dim, class Kernel>
std::string WcsphSolver<Dim, Kernel>::timeStepLimit() const {
    return stepLimit_;
}

template <int Dim, class Kernel>
std::vector<solvers::TimeStepCriterion> WcsphSolver<Dim, Kernel>::timeStepCriteria() const {
    double maxAcceleration2 = 0.0;
    const auto n = static_cast<std::ptrdiff_t>(set_.size());
#pragma omp parallel for schedule(static) reduction(max : maxAcceleration2)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (set_.kindOf(i) == particles::Kind::fluid) {
            maxAcceleration2 = std::max(maxAcceleration2, acceleration_[i].squaredNorm());
        }
    }
    // doc/theory.md §8.5: acoustic with the viscous rate, and the force criterion, times the
    // Courant number; the explicit-viscous limit of the model; maxDeltaT.
    const double acoustic = h_ / (eos_.soundSpeed() + h_ * maxViscousRate_);
    if (parallel_) {
        maxAcceleration2 = parallel_->communicator().max(maxAcceleration2);
    }
    const double force = maxAcceleration2 > 0.0 ? std::sqrt(h_ / std::sqrt(maxAcceleration2))
                                                : std::numeric_limits<double>::max();
    return {{"acoustic", courant_ * acoustic,
             "courantNumber h / (c0 + h max|v_ab . r_ab| / (r_ab^2 + eta^2))"},
            {"force", courant_ * force, "courantNumber sqrt(h / max|a|)"},
            {"viscous", viscousStepLimit_, "0.125 h^2 / (nu stiffness) of explicit viscosity"},
            {"maxDeltaT", maxDeltaT_, "time.maxDeltaT"}};
}

template <int Dim, class Kernel>
double WcsphSolver<Dim, Kernel>::physicalStableStep() const {
    const auto criteria = timeStepCriteria();
    const auto& limit = solvers::limitingCriterion(criteria);
    const double dt = limit.value;
    stepLimit_ = fixedDeltaT_ ? std::string("fixedDeltaT") : limit.name;
    if (fixedDeltaT_) {
        if (*fixedDeltaT_ > dt && !warnedFixedStep_) {
            warnedFixedStep_ = true;
            core::warning("fixedDeltaT = " + core::formatNumber(*fixedDeltaT_) +
                          " s is above the stable step " + core::formatNumber(dt) + " s");
        }
        return *fixedDeltaT_;
    }
    return dt;
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::advance(double dt, double newTime) {
    if (arkode_) {
        advanceArkode(dt, newTime);
        removeEscapedParticles();
        if (functions_) {
            executeFunctions();
        }
        return;
    }
    const auto [first, second] = integration::kickFractions(scheme_);
    kick(first * dt);
    updateDensity(dt);
    if (motions_) {
        motions_->setStepVelocity(set_, time_, dt); // the exact displacement of the step
    }
    drift(dt);
    if (motions_) {
        motions_->setVelocity(set_, newTime);
    }
    updateNeighbours();
    computeFluidPressure();
    updateWalls(newTime, dt);
    computeAcceleration();
    if (second > 0.0) {
        kick(second * dt);
    }
    if (implicitViscosity_) {
        solveViscosity(dt);
    }
    if (models::shifts(shifting_)) {
        shiftParticles(); // the lists of updateNeighbours still hold: no particle moved since
    }
    time_ = newTime;
    removeEscapedParticles();
    if (functions_) {
        executeFunctions();
    }
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::executeFunctions(bool force) {
    solvers::executeRunFunctions(parallel_.get(), *functions_, time_, set_, force);
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::advanceArkode(double dt, double newTime) {
    if (parallel_) {
        const solvers::StageTimer timer(stageTimes_.neighbours);
        redistribute(); // the stages' ghosts reach the skin beyond the support from here
        stepStart_ = set_.position;
    } else {
        putInCellOrder();
    }
    arkodeStats_ = arkode_->advance(set_, time_, newTime, dt, physicalStableStep());
    arkodeNextStep_ = arkodeStats_.nextStep;
    if (motions_) {
        motions_->setVelocity(set_, newTime);
    }
    {
        const solvers::StageTimer timer(stageTimes_.integration);
        integration::drift(set_, 0.0, domain_); // wrap into the periodic directions
    }
    computeFluidPressure(); // of the step's final density (the stages left the last stage's)
    time_ = newTime;
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::removeEscapedParticles() {
    if (parallel_) {
        bool removed = false;
        solvers::withWarmStart(implicitViscosity_.get(), set_.size(), [&](auto&... warm) {
            removed = parallel_->removeEscaped(outflow_, set_, time_, acceleration_, densityRate_,
                                               warm...);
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
    gather_.apply(acceleration_, *kept);
    gather_.apply(densityRate_, *kept);
    if (implicitViscosity_) {
        implicitViscosity_->keep(*kept, gather_);
    }
    const std::size_t n = set_.size();
    viscousVelocity_.resize(n, Vec::Zero());
    pOverRho2_.resize(n, 0.0);
    tensileR_.resize(tensile_.enabled() ? n : 0, 0.0);
    fluidCount_ = solvers::fluidCount(set_);
    if (functions_) {
        functions_->setRemovedMass(outflow_.totals().mass);
    }
    if (arkode_) {
        createArkodeIntegrator();
    }
    // The lists of the next density update, and of the leak check, are of the kept particles.
    wroteState_ = true;
    updateNeighbours();
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::putInCellOrder() {
    const solvers::StageTimer timer(stageTimes_.neighbours);
    reorderByCell();
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::reorderByCell() {
    // The particles and every array that follows them (the acceleration a leapfrog step starts
    // from, the density rate for output, the implicit solve's warm start), then the cell list of
    // the new order without binning the particles again.
    search_.build(set_.position);
    const auto& order = search_.cellOrder();
    set_.reorder(order, gather_);
    gather_.apply(acceleration_, order);
    gather_.apply(densityRate_, order);
    if (implicitViscosity_) {
        implicitViscosity_->reorder(order, gather_);
    }
    search_.adoptCellOrder();
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::stageRates(double t, integration::ParticleState<Dim>& y,
                                          integration::ParticleState<Dim>& rates) {
    // The stage's state into the particle arrays (a swap, not a copy), its rates out.
    y.swapWith(set_);
    if (motions_) {
        motions_->setVelocity(set_, t);
    }
    {
        const solvers::StageTimer timer(stageTimes_.neighbours);
        if (parallel_) {
            checkStageReach();
        }
        search_.findNeighbours(set_.position, set_.kind, ownedCount());
    }
    computeFluidPressure();
    updateWalls(t, 0.0);
    computeAcceleration();
    computeDensityRate();
    const solvers::StageTimer timer(stageTimes_.integration);
    const auto n = static_cast<std::ptrdiff_t>(set_.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const bool fixedWall = set_.kindOf(i) == particles::Kind::wall;
        rates.position[i] = fixedWall ? Vec::Zero() : set_.velocity[i];
        rates.velocity[i] = acceleration_[i];
        rates.density[i] = densityRate_[i];
    }
    y.swapWith(set_);
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::checkStageReach() const {
    // The ghosts reach defaultSkin x the support beyond it from the step's start (the
    // ParallelParticles of the constructor): a stage's pairs within the support are among them
    // while no particle has moved more than half of that since.
    const double half = 0.5 * defaultSkin * W_.supportRadius();
    double moved2 = 0.0;
    for (std::size_t i = 0; i < parallel_->owned(); ++i) {
        moved2 = std::max(moved2, (set_.position[i] - stepStart_[i]).squaredNorm());
    }
    moved2 = parallel_->communicator().max(moved2);
    if (moved2 > half * half) {
        // Every rank has the same largest move: the run loop treats it as a blow-up of the step
        // (one message, the last good state written), not as one rank's failure.
        throw solvers::CollectiveError(
            "a stage of the ARKODE step moved a particle " + core::formatNumber(std::sqrt(moved2)) +
            " m, more than the ghosts reach in a parallel run (" + core::formatNumber(half) +
            " m); take smaller steps (time.fixedDeltaT, time.courantNumber, time.maxDeltaT)");
    }
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::shiftParticles() {
    const solvers::StageTimer timer(stageTimes_.integration);
    double maxSpeed = solvers::fluidReport(set_, eos_.restDensity(),
                                           solvers::DensityError::absolute, ownedCount())
                          .maxSpeed;
    if (parallel_) {
        maxSpeed = parallel_->communicator().max(maxSpeed);
    }
    // The shifts of the sums computeAcceleration formed at these positions (no particle has
    // moved since).
    std::visit(
        [&](const auto& s) {
            s.move(set_, search_, W_, dx_, maxSpeed / eos_.soundSpeed(), shiftScratch_);
        },
        shifting_);
    if (parallel_) {
        parallel_->refresh(set_.position); // a ghost's own sums lack the neighbours beyond it
    }
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::kick(double dt) {
    const solvers::StageTimer timer(stageTimes_.integration);
    integration::kick(set_, acceleration_, dt);
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::updateDensity(double dt) {
    computeDensityRate();
    const solvers::StageTimer timer(stageTimes_.density);
    integration::advanceDensity(set_, densityRate_, dt);
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::computeDensityRate() {
    const solvers::StageTimer timer(stageTimes_.density);
    const double c0 = eos_.soundSpeed();
    const models::DiffusionParameters p{2.0 * delta_ * h_ * c0, eta2_,
                                        eos_.restDensity() / (c0 * c0)};
    models::DiffusionCatalogue::visit(diffusionModel_, [&]<class Diffusion>() {
        wcsph::computeDensityRate<Dim, Kernel, Diffusion>(set_, search_, W_, p, gravity_,
                                                          densityRate_);
    });
    if (parallel_) {
        parallel_->refresh(densityRate_);
    }
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::drift(double dt) {
    const solvers::StageTimer timer(stageTimes_.integration);
    integration::drift(set_, dt, domain_);
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::updateNeighbours() {
    const solvers::StageTimer timer(stageTimes_.neighbours);
    // The lists hold until a particle has moved half the skin (NeighbourSearch.hpp), or the
    // state was written: a restart from it lists again, so the run lists again too. In a
    // parallel run, until that happens on any rank.
    const bool hold = !wroteState_ && search_.listsHold(set_.position);
    if (parallel_ ? !parallel_->communicator().any(!hold) : hold) {
        return;
    }
    wroteState_ = false;
    if (!parallel_) {
        // Keep the particles in cell order, then list the neighbours.
        reorderByCell();
        search_.listNeighbours(set_.position, set_.kind);
        return;
    }
    redistribute();
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::redistribute() {
    // The owned particles to their ranks, in cell order there, then the ghosts after them:
    // only the owned particles get lists.
    solvers::withWarmStart(implicitViscosity_.get(), set_.size(), [&](auto&... warm) {
        parallel_->migrate(set_, acceleration_, densityRate_, warm...);
    });
    reorderByCell();
    solvers::withWarmStart(implicitViscosity_.get(), set_.size(), [&](auto&... warm) {
        parallel_->appendGhosts(set_, acceleration_, densityRate_, warm...);
    });
    search_.findNeighbours(set_.position, set_.kind, parallel_->owned());
    const std::size_t n = set_.size();
    viscousVelocity_.resize(n, Vec::Zero());
    pOverRho2_.resize(n, 0.0);
    tensileR_.resize(tensile_.enabled() ? n : 0, 0.0);
    countParticles();
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::computeFluidPressure() {
    const solvers::StageTimer timer(stageTimes_.walls);
    // Eq. 3-12 for the fluid; walls get theirs from the wall treatment.
    const auto n = static_cast<std::ptrdiff_t>(set_.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (set_.kindOf(i) == particles::Kind::fluid) {
            set_.pressure[i] = eos_.pressure(set_.density[i]);
        }
    }
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::updateWalls(double t, double dt) {
    const solvers::StageTimer timer(stageTimes_.walls);
    // The velocity the viscous terms see: the fluid's own, and the walls' no-slip one.
    const auto n = static_cast<std::ptrdiff_t>(set_.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (set_.kindOf(i) == particles::Kind::fluid) {
            viscousVelocity_[i] = set_.velocity[i];
        }
    }
    if (motions_) {
        motions_->acceleration(set_, t, wallAcceleration_);
    }
    models::WallState<Dim> state{set_,
                                 viscousVelocity_,
                                 search_,
                                 eos_,
                                 gravity_,
                                 dt,
                                 motions_ ? &wallAcceleration_ : nullptr};
    walls_->update(state, W_);
    if (parallel_) {
        // The walls' values come from their fluid neighbours, which a ghost wall lacks.
        parallel_->refresh(set_.pressure, set_.density, viscousVelocity_);
    }
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::computeAcceleration() {
    const solvers::StageTimer timer(stageTimes_.forces);
    // P / rho^2 and Monaghan's R_a (Eq. 3-17) once per particle, for the pair loop.
    const auto n = static_cast<std::ptrdiff_t>(set_.size());
    const bool withTensile = tensile_.enabled();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const double P = set_.pressure[i] + eos_.backgroundPressure();
        const double rho = set_.density[i];
        pOverRho2_[i] = P / (rho * rho);
        if (withTensile) {
            tensileR_[i] = tensile_.coefficient(P, rho);
        }
    }
    const AccelerationInputs<Dim> in{set_,      search_, viscousVelocity_, pOverRho2_,
                                     tensileR_, eta2_,   pressureGradient_};
    // The pair loop forms the particle shift's sums too (shiftParticles moves by them after the
    // step), and implicit viscosity's rows: it is not part of the acceleration, solveViscosity
    // applies it after the kick, at these positions.
    std::visit([&](const auto& shifting) { shifting.prepare(set_, W_, dx_, shiftScratch_); },
               shifting_);
    if (implicitViscosity_) {
        implicitViscosity_->prepareRows(set_, search_, W_, viscousWalls(), viscousVelocity_);
    }
    maxViscousRate_ = std::visit(
        [&](const auto& shifting) {
            return solvers::withViscousTerms<Dim>(
                viscosity_, implicitViscosity_.get(), set_,
                [&](const auto& viscosity, const auto& rows) {
                    return wcsph::computeAcceleration<Dim, Kernel>(in, W_, viscosity, tensile_,
                                                                   shifting, shiftScratch_, rows,
                                                                   gravity_, acceleration_);
                });
        },
        shifting_);
    if (parallel_) {
        parallel_->refresh(acceleration_);
        maxViscousRate_ = parallel_->communicator().max(maxViscousRate_);
    }
}

template <int Dim, class Kernel>
typename solvers::ImplicitViscosity<Dim>::WallVelocity
WcsphSolver<Dim, Kernel>::viscousWalls() const {
    // Adami walls mirror the solution inside the solve; dynamic walls enter with the velocity
    // updateWalls gave them (their own).
    using Walls = typename solvers::ImplicitViscosity<Dim>::WallVelocity;
    return mirroredWalls_ ? Walls::mirrored : Walls::fixed;
}

template <int Dim, class Kernel>
typename postprocessing::Physics<Dim>::PairAcceleration
WcsphSolver<Dim, Kernel>::pairAcceleration(std::size_t a, std::size_t b) const {
    // The term of the last computeAcceleration: its P / rho^2, R_a and viscous velocities
    // (viscousVelocity_[a] is the fluid particle's velocity then).
    const AccelerationInputs<Dim> in{set_,      search_, viscousVelocity_, pOverRho2_,
                                     tensileR_, eta2_,   pressureGradient_};
    return models::withViscosity(viscosity_, [&](const auto& viscosity) {
        const auto t = wcsph::pairTerms(in, W_, viscosity, tensile_, tensile_.enabled(),
                                        set_.position[a], viscousVelocity_[a], set_.density[a],
                                        pOverRho2_[a], in.tensileOf(a), b);
        return typename postprocessing::Physics<Dim>::PairAcceleration{t.pressure, t.viscous};
    });
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::solveViscosity(double dt) {
    const solvers::StageTimer timer(stageTimes_.viscosity);
    // Eq. 3-22, with the rows computeAcceleration formed at these positions (no particle has
    // moved since).
    lastViscousSolve_ = solvers::solveFormedRows(*implicitViscosity_, viscosity_, set_, search_,
                                                 viscousWalls(), dt);
}

template <int Dim, class Kernel>
solvers::StepReport WcsphSolver<Dim, Kernel>::report() const {
    auto r = solvers::fluidReport(set_, eos_.restDensity(), solvers::DensityError::absolute,
                                  ownedCount());
    if (parallel_) {
        r = parallel_->combine(r, solvers::fluidCount(set_, ownedCount()));
        r.extra += parallel_->logFields();
    }
    char extra[128];
    if (implicitViscosity_) {
        std::snprintf(extra, sizeof extra, "  viscousIterations = %d  viscousResidual = %.2g",
                      lastViscousSolve_.iterations, lastViscousSolve_.residual);
        r.extra += extra;
        solvers::addViscousSolveWarning(lastViscousSolve_, r);
    }
    if (const double mach = r.maxSpeed / eos_.soundSpeed(); mach > 0.1) {
        r.warnings.push_back({"Mach number above 0.1",
                              "max|v| " + core::formatNumber(r.maxSpeed) + " m/s is Mach " +
                                  core::formatNumber(mach) + " of soundSpeed " +
                                  core::formatNumber(eos_.soundSpeed()) +
                                  " m/s: the density varies by more than 1 %; raise soundSpeed"});
    }
    if (arkode_ && arkode_->adaptive()) {
        std::snprintf(extra, sizeof extra,
                      "  arkodeSteps = %ld  rejectedSteps = %ld  errorEstimate = %.2g",
                      arkodeStats_.steps, arkodeStats_.rejected, arkodeStats_.errorEstimate);
        r.extra += extra;
    }
    solvers::addOutflow(outflow_, r);
    return r;
}

template <int Dim, class Kernel>
io::Extras
WcsphSolver<Dim, Kernel>::extras(std::size_t count, const std::vector<Vec>& acceleration,
                                 const std::vector<double>& densityRate, double maxViscousRate,
                                 const std::vector<Vec>& viscousChange, double arkodeNextStep,
                                 const typename Outflow::Totals& removed) const {
    io::Extras e;
    e.fieldValues["smoothingLength"] = h_; // for ParaView's SPH filters, with the kernel's name
    e.fieldStrings["kernel"] = Kernel::name;
    outflow_.addTo(e, removed);
    io::ExtraArray a{"acceleration", 3, std::vector<double>(3 * count, 0.0)};
    for (std::size_t i = 0; i < count; ++i) {
        for (int k = 0; k < Dim; ++k) {
            a.values[3 * i + static_cast<std::size_t>(k)] = acceleration[i][k];
        }
    }
    e.arrays.push_back(std::move(a));
    e.arrays.push_back(
        {"densityRate", 1,
         std::vector<double>(densityRate.begin(),
                             densityRate.begin() + static_cast<std::ptrdiff_t>(count))});
    e.fieldValues["soundSpeed"] = eos_.soundSpeed();
    e.fieldValues["maxViscousRate"] = maxViscousRate;
    e.regions = regions_;
    if (arkode_) {
        e.fieldValues["arkodeNextStep"] = arkodeNextStep;
    }
    if (implicitViscosity_ && viscousChange.size() == acceleration.size()) {
        e.arrays.push_back(solvers::ImplicitViscosity<Dim>::toExtraArray(viscousChange, count));
    }
    return e;
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::write(const fs::path& caseDir) const {
    wroteState_ = true;
    writeState(caseDir, time_, set_, ownedCount(),
               extras(ownedCount(), acceleration_, densityRate_, maxViscousRate_,
                      implicitViscosity_ ? implicitViscosity_->lastChange() : std::vector<Vec>{},
                      arkodeNextStep_, outflow_.totals()));
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::writeState(const fs::path& caseDir, double time,
                                          const particles::ParticleSet<Dim>& set, std::size_t owned,
                                          const io::Extras& extras) const {
    solvers::writeRunState(parallel_.get(), caseDir, time, set, owned, dx_, extras);
}

template <int Dim, class Kernel>
std::optional<std::string> WcsphSolver<Dim, Kernel>::diagnoseBlowUp() const {
    const auto bad = solvers::diagnoseFluid(set_, eos_.restDensity(), leaks_, search_);
    return parallel_ ? parallel_->communicator().first(bad) : bad;
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::keepGoodState() {
    good_.set = set_;
    good_.owned = ownedCount();
    good_.acceleration = acceleration_;
    good_.densityRate = densityRate_;
    good_.time = time_;
    good_.maxViscousRate = maxViscousRate_;
    if (implicitViscosity_) {
        good_.viscousChange = implicitViscosity_->lastChange();
    }
    good_.arkodeNextStep = arkodeNextStep_;
    good_.removed = outflow_.totals();
}

template <int Dim, class Kernel>
void WcsphSolver<Dim, Kernel>::writeGoodState(const fs::path& caseDir) const {
    writeState(caseDir, good_.time, good_.set, good_.owned,
               extras(good_.owned, good_.acceleration, good_.densityRate, good_.maxViscousRate,
                      good_.viscousChange, good_.arkodeNextStep, good_.removed));
}

std::unique_ptr<solvers::StepSolver> createWcsphSolver(const fs::path& caseDir,
                                                       const io::SphDict& sph, std::ostream& log,
                                                       const solvers::SetupMode& mode) {
    return solvers::createSolver<WcsphSolver>(caseDir, sph, log, mode);
}

// The kernels that tests and benchmarks construct this class with directly; createSolver above
// instantiates it for every kernel of kernels::KernelCatalogue.
template class WcsphSolver<2, kernels::CubicSpline<2>>;
template class WcsphSolver<2, kernels::WendlandC2<2>>;
template class WcsphSolver<2, kernels::QuinticSpline<2>>;
template class WcsphSolver<3, kernels::CubicSpline<3>>;
template class WcsphSolver<3, kernels::WendlandC2<3>>;
template class WcsphSolver<3, kernels::QuinticSpline<3>>;

} // namespace sluice::wcsph
