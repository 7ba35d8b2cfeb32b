#pragma once
// StepSolver: what the time loop (runTimeLoop) drives. A solver owns its particles and knows
// its stable time step; the loop decides when to step, write, report and stop. One virtual
// call per step, never per particle.

#include <filesystem>
#include <optional>
#include <string>

namespace sluice::solvers {

/// What a step's log line shows.
struct StepReport {
    double maxSpeed = 0.0;         ///< largest fluid speed [m/s]
    double meanDensityError = 0.0; ///< mean |rho / rho0 - 1| over the fluid [-]
    double maxDensityError = 0.0;  ///< largest |rho / rho0 - 1| [-]
    std::string extra;             ///< solver-specific fields (iterations, ...)
};

class StepSolver {
public:
    virtual ~StepSolver() = default;

    virtual double time() const = 0;
    virtual std::size_t particleCount() const = 0;
    virtual std::size_t fluidParticleCount() const = 0;
    /// The largest stable step from the current state [s] (courantNumber, maxDeltaT applied).
    virtual double stableTimeStep() const = 0;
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
};

} // namespace sluice::solvers
