// SPDX-License-Identifier: Apache-2.0
#include "ArkodeIntegrator.hpp"

#include <arkode/arkode_erkstep.h>
#include <sundials/sundials_context.h>

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <utility>

namespace sluice::integration {

namespace {

/// ARKODE's safety factor on the stability hook's step (its default; 1 is not accepted).
constexpr double cflFraction = 0.5;

void check(int status, const char* what) {
    if (status < 0) {
        throw std::runtime_error(std::string("ARKODE: ") + what + " failed (" +
                                 std::to_string(status) + ")");
    }
}

} // namespace

template <int Dim>
ArkodeIntegrator<Dim>::ArkodeIntegrator(const Settings& settings, std::size_t particles, Rhs rhs,
                                        const RankReductions* ranks)
    : settings_(settings)
    , rhs_(std::move(rhs))
    , ranks_(ranks) {
    const auto& names = arkodeMethodNames();
    if (std::find(names.begin(), names.end(), settings.method) == names.end()) {
        std::string list;
        for (const auto& n : names) {
            list += (list.empty() ? "" : ", ") + n;
        }
        throw std::invalid_argument("unknown ERK table '" + settings.method +
                                    "'; valid methods: " + list);
    }
    ARKodeButcherTable table = ARKodeButcherTable_LoadERKByName(settings.method.c_str());
    if (!table) {
        throw std::invalid_argument("SUNDIALS does not know the ERK table '" + settings.method +
                                    "'");
    }
    order_ = table->q;
    const bool embedded = table->d != nullptr;
    ARKodeButcherTable_Free(table);
    if (settings.adaptive && !embedded) {
        throw std::invalid_argument(settings.method +
                                    " has no embedded method, so adaptive: true cannot estimate "
                                    "its error; choose a table with three numbers in its name");
    }
    check(SUNContext_Create(nullptr, &context_), "SUNContext_Create");
    create(particles);
}

template <int Dim>
void ArkodeIntegrator<Dim>::create(std::size_t n) {
    destroy();
    y_ = newParticleStateVector<Dim>(n, context_, ranks_);
    size_ = n;
    scratch_ = N_VClone(y_);
    weights_ = N_VClone(y_);
    arkode_ = ERKStepCreate(&ArkodeIntegrator::rhsCallback, 0.0, y_, context_);
    if (!arkode_) {
        throw std::runtime_error("ARKODE: ERKStepCreate failed");
    }
    ARKodeButcherTable table = ARKodeButcherTable_LoadERKByName(settings_.method.c_str());
    const int status = ERKStepSetTable(arkode_, table);
    ARKodeButcherTable_Free(table);
    check(status, "ERKStepSetTable");
    check(ERKStepSetUserData(arkode_, this), "ERKStepSetUserData");
    check(ERKStepSetMaxNumSteps(arkode_, 100000), "ERKStepSetMaxNumSteps");
    check(ERKStepSetCFLFraction(arkode_, cflFraction), "ERKStepSetCFLFraction");
    if (settings_.adaptive) {
        check(
            ERKStepSStolerances(arkode_, settings_.relativeTolerance, settings_.absoluteTolerance),
            "ERKStepSStolerances");
    }
}

template <int Dim>
void ArkodeIntegrator<Dim>::destroy() {
    if (arkode_) {
        ERKStepFree(&arkode_);
    }
    for (N_Vector* v : {&y_, &scratch_, &weights_}) {
        if (*v) {
            N_VDestroy(*v);
            *v = nullptr;
        }
    }
}

template <int Dim>
ArkodeIntegrator<Dim>::~ArkodeIntegrator() {
    destroy();
    SUNContext_Free(&context_);
}

template <int Dim>
int ArkodeIntegrator<Dim>::rhsCallback(double t, N_Vector y, N_Vector dydt, void* self) {
    auto& me = *static_cast<ArkodeIntegrator*>(self);
    try {
        me.rhs_(t, particleState<Dim>(y), particleState<Dim>(dydt));
    } catch (...) {
        me.failure_ = std::current_exception(); // advance() throws it
        return -1;                              // unrecoverable: ARK_RHSFUNC_FAIL
    }
    return 0;
}

template <int Dim>
int ArkodeIntegrator<Dim>::stabilityCallback(N_Vector, double, double* step, void* self) {
    // The solver's stable step already holds its Courant number; ARKODE takes cflFraction of
    // what this returns.
    *step = static_cast<ArkodeIntegrator*>(self)->stableStep_ / cflFraction;
    return 0;
}

template <int Dim>
typename ArkodeIntegrator<Dim>::Stats
ArkodeIntegrator<Dim>::advance(particles::ParticleSet<Dim>& set, double t, double tEnd,
                               double firstStep, double stableStep) {
    if (set.size() != size_) {
        create(set.size()); // ARKODE's vectors for the particles there are now
    }
    auto& y = particleState<Dim>(y_);
    y.swapWith(set); // the particles' arrays are the state now
    stableStep_ = stableStep;
    Stats s;
    try {
        check(ERKStepReInit(arkode_, &ArkodeIntegrator::rhsCallback, t, y_), "ERKStepReInit");
        check(ERKStepSetStopTime(arkode_, tEnd), "ERKStepSetStopTime");
        double reached = t;
        if (settings_.adaptive) {
            check(ERKStepSetInitStep(arkode_, std::min(firstStep, tEnd - t)), "ERKStepSetInitStep");
            check(ERKStepSetStabilityFn(arkode_, &ArkodeIntegrator::stabilityCallback, this),
                  "ERKStepSetStabilityFn");
            check(ERKStepEvolve(arkode_, tEnd, y_, &reached, ARK_NORMAL), "ERKStepEvolve");
            check(ERKStepGetEstLocalErrors(arkode_, scratch_), "ERKStepGetEstLocalErrors");
            check(ERKStepGetErrWeights(arkode_, weights_), "ERKStepGetErrWeights");
            s.errorEstimate = N_VWrmsNorm(scratch_, weights_);
        } else {
            check(ERKStepSetFixedStep(arkode_, tEnd - t), "ERKStepSetFixedStep");
            check(ERKStepEvolve(arkode_, tEnd, y_, &reached, ARK_ONE_STEP), "ERKStepEvolve");
        }
        check(ERKStepGetNumSteps(arkode_, &s.steps), "ERKStepGetNumSteps");
        check(ERKStepGetNumErrTestFails(arkode_, &s.rejected), "ERKStepGetNumErrTestFails");
        check(ERKStepGetCurrentStep(arkode_, &s.nextStep), "ERKStepGetCurrentStep");
    } catch (...) {
        y.swapWith(set);
        if (failure_) {
            // The right-hand side's own error, not ARKODE's report of it.
            std::exception_ptr failure = std::exchange(failure_, nullptr);
            std::rethrow_exception(failure);
        }
        throw;
    }
    y.swapWith(set); // the solution back into the particles
    return s;
}

template class ArkodeIntegrator<2>;
template class ArkodeIntegrator<3>;

} // namespace sluice::integration
