// SPDX-License-Identifier: Apache-2.0
#pragma once
// StepSolver: what the time loop (runTimeLoop) drives. A solver owns its particles and knows
// its stable time step; the loop decides when to step, write, report and stop. One virtual
// call per step, never per particle.

#include <algorithm>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sluice::parallel {
class Communicator;
}

namespace sluice::solvers {

/// Something a step did that the user should know of: an iterative solve that stopped before
/// its tolerance, a Mach number above 0.1. The run loop prints the first few of each kind and
/// counts them all in the end summary.
struct StepWarning {
    std::string kind;    ///< "pressure solve not converged", ...
    std::string message; ///< the details of this step
};

/// What a step's log line shows.
struct StepReport {
    double maxSpeed = 0.0;         ///< largest fluid speed [m/s]
    double meanSpeed = 0.0;        ///< mean fluid speed [m/s]
    double meanDensityError = 0.0; ///< mean |rho / rho0 - 1| over the fluid [-]
    double maxDensityError = 0.0;  ///< largest |rho / rho0 - 1| [-]
    std::string extra;             ///< solver-specific fields (iterations, ...)
    std::vector<StepWarning> warnings;
    long removedParticles = 0; ///< fluid particles removed since t = 0 (Outflow.hpp)
    double removedMass = 0.0;  ///< their mass [kg (2D: kg/m)]
};

/// One bound on the time step, for the log and checkCase: its name and value [s].
struct TimeStepCriterion {
    std::string name;  ///< "acoustic", "force", "viscous", "velocity", "maxDeltaT"
    double value;      ///< [s]; std::numeric_limits<double>::max() where it does not bind
    std::string words; ///< what it is, e.g. "courantNumber h / (c0 + h max viscous rate)"
};

/// The criterion that gives the smallest step.
inline const TimeStepCriterion& limitingCriterion(const std::vector<TimeStepCriterion>& c) {
    return *std::min_element(c.begin(), c.end(),
                             [](const auto& a, const auto& b) { return a.value < b.value; });
}

class StepSolver {
public:
    virtual ~StepSolver() = default;

    virtual double time() const = 0;
    virtual std::size_t particleCount() const = 0;
    virtual std::size_t fluidParticleCount() const = 0;
    /// dx of the case [m]
    virtual double particleSpacing() const = 0;
    /// h of the kernel [m]: the length of the log's Courant number |v| deltaT / h
    virtual double smoothingLength() const = 0;
    /// The largest stable step from the current state [s] (courantNumber, maxDeltaT applied).
    virtual double stableTimeStep() const = 0;
    /// The bounds on the step from the current state (stableTimeStep is the smallest, unless
    /// fixedDeltaT or ARKODE's error control sets it).
    virtual std::vector<TimeStepCriterion> timeStepCriteria() const = 0;
    /// What set the last stableTimeStep(), for the log: the limiting criterion's name, or what
    /// overrides the criteria ("fixedDeltaT", "arkodeErrorControl"). The solvers keep it from
    /// that call; this default evaluates the criteria again.
    virtual std::string timeStepLimit() const { return limitingCriterion(timeStepCriteria()).name; }
    /// One step of size dt; afterwards time() is exactly `newTime` (which is time() + dt up to
    /// round-off, so that write times are hit exactly).
    virtual void advance(double dt, double newTime) = 0;
    virtual StepReport report() const = 0;
    /// Writes the current state as the time directory of time().
    virtual void write(const std::filesystem::path& caseDir) const = 0;
    /// Keeps a copy of the current state as the last good one.
    virtual void keepGoodState() = 0;
    /// Writes the last good state kept (after a blow-up).
    virtual void writeGoodState(const std::filesystem::path& caseDir) const = 0;
    /// A description of what went wrong (NaN, a particle far out, density error over 100 %),
    /// naming the first bad particles, or nothing when the state is sound.
    virtual std::optional<std::string> diagnoseBlowUp() const = 0;
    /// The ranks of a parallel run (-parallel), or nothing for a serial one: the run loop
    /// agrees with the other ranks on signals and errors through it.
    virtual const parallel::Communicator* communicator() const { return nullptr; }
};

/// An error every rank of a parallel run throws at the same point, having agreed on it (so
/// the run loop may write the last good state with all ranks); any other error on one rank
/// ends the whole parallel run (MPI_Abort), since the others wait for it.
class CollectiveError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace sluice::solvers
