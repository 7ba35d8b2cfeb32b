// SPDX-License-Identifier: Apache-2.0
#pragma once
// ArkodeIntegrator: SUNDIALS ARKODE's explicit Runge-Kutta stepper (ERKStep) over a particle
// state y = (x, v, rho), dy/dt = (v, a(y), drho/dt(y)), for integrator.type: arkode.
//
// The state lives in a ParticleStateVector: before a step the particle arrays are swapped into
// it, after the step the solution is swapped back, and the right-hand side is handed each stage
// as a ParticleState it may swap into the ParticleSet (no stage is copied). The Butcher table is
// chosen by its SUNDIALS name (`method`). Fixed mode takes one step of the solver's stable
// step; adaptive mode lets ARKODE's error control choose the steps to each time the run loop
// asks for, with relativeTolerance / absoluteTolerance and the solver's stable step as a cap
// (ERKStepSetStabilityFn). Between steps the particles are put in cell order, so ARKODE is
// re-initialised at every step (ERKStepReInit): the only history it keeps is the step it
// proposes next, which the solver writes with each time directory, so a restart continues bit
// for bit. When the number of particles changed since the last step (particles removed, or a
// parallel run's migration and ghosts) ARKODE's memory is made anew for them first.
//
// Over the ranks of a parallel run (RankReductions) each rank integrates its owned particles
// and its ghosts, whose rates the solver refreshes from their owners each stage; ARKODE's norms
// count the owned particles, summed over the ranks, so every rank takes the same steps.
//
// Which tables suit SPH: the sound waves of WCSPH are undamped oscillations, eigenvalues on the
// imaginary axis, and only tables whose stability region covers part of it keep them bounded:
// the third-order and higher ones (BOGACKI_SHAMPINE_4_2_3, ZONNEVELD_5_3_4, ARK436L2SA_ERK_6_3_4,
// DORMAND_PRINCE_7_4_5, ...). HEUN_EULER_2_1_2 (second order) grows them slowly unless the
// density diffusion and viscosity damp them. Leapfrog stays the default: one force evaluation
// and one neighbour search per step against s of each for an s-stage table, symplectic, and
// stable on the imaginary axis up to its Courant limit.
//
// Example specification (system/sphDict):
//   integrator:
//     type: arkode
//     arkode:
//       method: ARKODE_BOGACKI_SHAMPINE_4_2_3
//       adaptive: true
//       relativeTolerance: 1.0e-4
//       absoluteTolerance: 1.0e-8
//
// Reference: D.R. Reynolds et al., ARKODE: a flexible IVP solver infrastructure for one-step
// methods, ACM Trans. Math. Softw. 49(2), 2023; SUNDIALS 6.4 ERKStep documentation.

#include "integration/ArkodeMethods.hpp"
#include "integration/ParticleStateVector.hpp"

#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace sluice::integration {

template <int Dim>
class ArkodeIntegrator {
public:
    struct Settings {
        std::string method = "ARKODE_BOGACKI_SHAMPINE_4_2_3";
        bool adaptive = false;
        double relativeTolerance = 1.0e-4;
        double absoluteTolerance = 1.0e-8;
    };
    /// What one advance() did.
    struct Stats {
        long steps = 0;             ///< ARKODE steps taken
        long rejected = 0;          ///< steps the error test rejected (adaptive)
        double errorEstimate = 0.0; ///< weighted RMS local error of the last step (adaptive; <= 1)
        double nextStep = 0.0;      ///< the step ARKODE proposes next [s]
    };
    /// rhs(t, y, dydt): the rates of the state y; y may be swapped into a ParticleSet and back.
    using Rhs = std::function<void(double, ParticleState<Dim>&, ParticleState<Dim>&)>;

    /// Throws std::invalid_argument naming the valid tables for an unknown method, or when
    /// adaptive asks for a table without an embedding. ranks: a parallel run's reductions
    /// (which must outlive the integrator), or null.
    ArkodeIntegrator(const Settings& settings, std::size_t particles, Rhs rhs,
                     const RankReductions* ranks = nullptr);
    ~ArkodeIntegrator();
    ArkodeIntegrator(const ArkodeIntegrator&) = delete;
    ArkodeIntegrator& operator=(const ArkodeIntegrator&) = delete;

    /// Takes set's positions, velocities and densities from t to tEnd: one step (fixed), or the
    /// steps the error control needs, the first one `firstStep` long, none above stableStep
    /// (adaptive).
    Stats advance(particles::ParticleSet<Dim>& set, double t, double tEnd, double firstStep,
                  double stableStep);

    int order() const { return order_; }
    bool adaptive() const { return settings_.adaptive; }
    const std::string& method() const { return settings_.method; }

private:
    static int rhsCallback(double t, _generic_N_Vector* y, _generic_N_Vector* dydt, void* self);
    static int stabilityCallback(_generic_N_Vector* y, double t, double* step, void* self);
    /// ARKODE's memory and vectors for n particles (anew: the only history is the next step).
    void create(std::size_t n);
    void destroy();

    Settings settings_;
    Rhs rhs_;
    const RankReductions* ranks_;
    int order_ = 0;
    double stableStep_ = 0.0;
    std::size_t size_ = 0;       ///< the particles ARKODE's vectors hold
    std::exception_ptr failure_; ///< what the right-hand side threw in this advance()
    _SUNContext* context_ = nullptr;
    _generic_N_Vector* y_ = nullptr;
    _generic_N_Vector* scratch_ = nullptr; ///< for the error estimate
    _generic_N_Vector* weights_ = nullptr;
    void* arkode_ = nullptr;
};

} // namespace sluice::integration
