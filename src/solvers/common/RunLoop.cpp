// SPDX-License-Identifier: Apache-2.0
#include "RunLoop.hpp"

#include "core/Clock.hpp"
#include "core/OutputError.hpp"
#include "core/Strings.hpp"
#include "core/Time.hpp"
#include "parallel/Communicator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace sluice::solvers {

namespace {

volatile std::sig_atomic_t pendingSignal = 0;

extern "C" void onSignal(int signo) {
    pendingSignal = signo;
}

std::string format(const char* fmt, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, fmt, value);
    return buffer;
}

using Clock = std::chrono::steady_clock;

/// One step's block of the log, in OpenFOAM's layout (doc/case-format.md, "The solver's log"):
/// foamLog's patterns read Time, deltaT, the Courant numbers and the two times.
void logStep(std::ostream& log, double time, double dt, const std::string& limitedBy,
             const StepReport& r, const StepSolver& solver) {
    const double h = solver.smoothingLength();
    std::string extra = r.extra;
    extra.erase(0, extra.find_first_not_of(' '));
    // Enough digits that consecutive steps differ (OpenFOAM's timePrecision grows so too).
    const int digits = 6 + std::max(0, static_cast<int>(std::ceil(std::log10(time / dt))) - 4);
    char timeText[48];
    std::snprintf(timeText, sizeof timeText, "%.*g", digits, time);
    log << "Time = " << timeText << "\n\n"
        << "deltaT = " << format("%.6g", dt) << "  limitedBy = " << limitedBy << "\n"
        << "Courant Number mean: " << format("%.4g", r.meanSpeed * dt / h)
        << " max: " << format("%.4g", r.maxSpeed * dt / h) << "\n"
        << "particles = " << solver.particleCount() << "  fluid = " << solver.fluidParticleCount()
        << "  maxSpeed = " << format("%.3g", r.maxSpeed) << " m/s\n"
        << "densityError mean: " << format("%.3g", 100.0 * r.meanDensityError)
        << " % max: " << format("%.3g", 100.0 * r.maxDensityError) << " %\n"
        << (extra.empty() ? std::string() : extra + "\n")
        << "ExecutionTime = " << format("%.2f", core::cpuSeconds())
        << " s  ClockTime = " << format("%.0f", core::clockSeconds()) << " s\n\n";
}

} // namespace

namespace {

int timeLoop(StepSolver& solver, const RunSettings& settings, const std::filesystem::path& caseDir,
             std::ostream& log) {
    const core::WriteSchedule schedule(0.0, settings.endTime, settings.writeInterval);
    const double startTime = solver.time();
    const auto wallStart = Clock::now();
    auto lastProgress = wallStart;
    const auto elapsed = [&] {
        return std::chrono::duration<double>(Clock::now() - wallStart).count();
    };
    long steps = 0;
    double dtSum = 0.0;
    std::map<std::string, long> warnings; ///< StepWarning kind -> steps that had it
    constexpr long printedWarnings = 3;   ///< of each kind; the rest are counted
    StepReport lastReport;                ///< the removals, for the end summary

    log << "Starting time loop at t = " << core::formatNumber(startTime)
        << " s to endTime = " << core::formatNumber(settings.endTime) << " s\n";

    const parallel::Communicator* const ranks = solver.communicator();
    while (solver.time() < settings.endTime * (1.0 - 1e-12)) {
        if (ranks) {
            // mpirun passes SIGINT and SIGTERM to every rank, but not at the same instant.
            pendingSignal = static_cast<int>(ranks->max(static_cast<double>(pendingSignal)));
        }
        if (pendingSignal != 0) {
            if (settings.writeTimeDirectories) {
                solver.write(caseDir);
            }
            log << "\nSignal " << pendingSignal
                << " received: wrote the state at t = " << core::formatNumber(solver.time())
                << " s to " << core::timeName(solver.time()) << "/ and stopped.\n";
            log.flush();
            return 128 + pendingSignal;
        }
        const double t = solver.time();
        const double stable = solver.stableTimeStep();
        double dt = stable;
        double newTime = t + dt;
        const double nextWrite = schedule.nextWriteTime(t);
        const double remaining = nextWrite - t;
        if (newTime >= nextWrite - 1e-9 * dt) {
            newTime = nextWrite;
            dt = remaining;
        } else if (remaining < 2.0 * dt) {
            // Two even steps to the write time rather than a full one and a sliver (a sliver of
            // 1e-8 s followed an 8e-6 s step; IISPH's pressure solve scales with 1 / dt^2).
            dt = 0.5 * remaining;
            newTime = t + dt;
        }

        // What set the step, taken from the state before it, for the steps the log shows.
        const bool last = newTime >= settings.endTime * (1.0 - 1e-12);
        const bool logged =
            settings.logInterval > 0 && ((steps + 1) % settings.logInterval == 0 || last);
        std::string limitedBy;
        if (logged) {
            limitedBy =
                dt < stable * (1.0 - 1e-12) ? std::string("writeTime") : solver.timeStepLimit();
        }

        solver.keepGoodState();
        std::optional<std::string> bad;
        try {
            solver.advance(dt, newTime);
            bad = solver.diagnoseBlowUp();
        } catch (const core::OutputError&) {
            throw; // a function object's file could not be written: not a blow-up
        } catch (const CollectiveError& e) {
            bad = e.what(); // every rank has it
        } catch (const std::exception& e) {
            if (ranks) {
                // This rank alone (any error, a failed allocation too): the others wait for it
                // in the step, so the run ends here.
                std::fprintf(stderr,
                             "Error: rank %d, in the step from t = %s s: %s\nThe parallel run "
                             "stops without writing its state.\n",
                             ranks->rank(), core::formatNumber(t).c_str(), e.what());
                std::fflush(stderr);
                MPI_Abort(ranks->handle(), 2);
            }
            if (dynamic_cast<const std::runtime_error*>(&e) == nullptr) {
                throw;
            }
            // A step that cannot go on (a position that is not finite reaching the neighbour
            // search, a particle far out of the domain) is a blow-up too: the last good state
            // is written and the run stops with the same message.
            bad = e.what();
        }
        ++steps;
        dtSum += dt;

        if (bad) {
            if (settings.writeTimeDirectories) {
                solver.writeGoodState(caseDir);
            }
            log.flush();
            std::cerr << "Error: the simulation blew up in the step from t = "
                      << core::formatNumber(t) << " s to " << core::formatNumber(newTime)
                      << " s: " << *bad << "\nThe last good state (t = " << core::formatNumber(t)
                      << " s) is in " << (caseDir / core::timeName(t)).string() << "/\n";
            return 2;
        }

        const StepReport r = solver.report();
        lastReport.removedParticles = r.removedParticles;
        lastReport.removedMass = r.removedMass;
        for (const auto& w : r.warnings) {
            const long count = ++warnings[w.kind];
            if (count <= printedWarnings) {
                log << "Warning: t = " << core::formatNumber(newTime) << " s: " << w.message
                    << (count == printedWarnings
                            ? " (further '" + w.kind + "' warnings are counted in the summary)"
                            : std::string())
                    << "\n";
            }
        }
        if (logged) {
            logStep(log, newTime, dt, limitedBy, r, solver);
        }
        const bool writeTime = schedule.isWriteTime(newTime);
        if (writeTime && settings.writeTimeDirectories) {
            solver.write(caseDir);
            log << "Wrote " << core::timeName(newTime) << "/\n";
        }
        if (settings.observer) {
            settings.observer(newTime, writeTime);
        }
        const auto now = Clock::now();
        if (std::chrono::duration<double>(now - lastProgress).count() >=
            settings.progressInterval) {
            lastProgress = now;
            const double fraction = (newTime - startTime) / (settings.endTime - startTime);
            const double spent = elapsed();
            log << "Progress: " << format("%.1f", 100.0 * fraction)
                << " % (t = " << core::formatNumber(newTime) << " of "
                << core::formatNumber(settings.endTime) << " s), elapsed " << format("%.0f", spent)
                << " s, remaining about "
                << format("%.0f", fraction > 0.0 ? spent * (1.0 - fraction) / fraction : 0.0)
                << " s\n";
            log.flush();
        }
    }

    const double wall = elapsed();
    log << "\nEnd: " << steps << " steps to t = " << core::formatNumber(solver.time())
        << " s, mean deltaT = " << format("%.3g", steps ? dtSum / static_cast<double>(steps) : 0.0)
        << " s, ExecutionTime = " << format("%.2f", core::cpuSeconds())
        << " s, ClockTime = " << format("%.0f", core::clockSeconds()) << " s, time loop "
        << format("%.2f", wall) << " s wall, "
        << format("%.3g", wall > 0.0 ? static_cast<double>(solver.fluidParticleCount()) *
                                           static_cast<double>(steps) / wall
                                     : 0.0)
        << " fluid particle-steps/s\n";
    for (const auto& [kind, count] : warnings) {
        log << "Warning: " << kind << " in " << count << " of the " << steps << " steps\n";
    }
    if (lastReport.removedParticles > 0) {
        log << "Removed " << lastReport.removedParticles
            << " fluid particles since t = 0 for leaving the allowed region, mass "
            << core::formatNumber(lastReport.removedMass) << " kg (2D: kg/m)"
            << " (listed in postProcessing/removedParticles/)\n";
    }
    log.flush();
    return 0;
}

} // namespace

int runTimeLoop(StepSolver& solver, const RunSettings& settings,
                const std::filesystem::path& caseDir, std::ostream& log) {
    pendingSignal = 0;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    // A file size limit (ulimit -f) then fails the write instead of killing the process, so
    // that it ends as a full disk does.
    std::signal(SIGXFSZ, SIG_IGN);
    int status = 0;
    try {
        status = timeLoop(solver, settings, caseDir, log);
    } catch (const core::OutputError& e) {
        log.flush();
        const auto latest = core::latestTime(caseDir);
        std::cerr << "Error: t = " << core::formatNumber(solver.time()) << " s: " << e.what()
                  << ".\nThe run stopped; nothing complete was overwritten. "
                  << (latest ? "The last complete time directory is " +
                                   (caseDir / latest->name).string() +
                                   "/ (startFrom: latestTime continues from it)."
                             : std::string("No time directory was written."))
                  << "\n";
        status = 3;
    }
    // SIGXFSZ stays ignored: the files closed at exit would meet the same limit.
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    return status;
}

} // namespace sluice::solvers
