// SPDX-License-Identifier: Apache-2.0
#pragma once
// createSolver: builds a solver class template Solver<Dim, Kernel> for a case, with the
// dimension and the kernel of its system/sphDict, so that every pair loop is compiled for them.
// Each solver's create function (createWcsphSolver, createIisphSolver) is this with its class.

#include "io/TimeDirectories.hpp"
#include "kernels/Kernels.hpp"
#include "solvers/common/CaseSetup.hpp"
#include "solvers/common/ParallelParticles.hpp"
#include "solvers/common/StepSolver.hpp"

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <stdexcept>

namespace sluice::solvers {

template <template <int, class> class Solver, int Dim>
std::unique_ptr<StepSolver> createSolver(CaseData<Dim> data, std::ostream& log) {
    // Instantiates Solver<Dim, K> for every kernel K of the catalogue.
    return kernels::KernelCatalogue<Dim>::visit(
        data.sph.kernel.type, [&]<class Kernel>() -> std::unique_ptr<StepSolver> {
            return std::make_unique<Solver<Dim, Kernel>>(std::move(data), log);
        });
}

/// @param mode  a run (the defaults), checkCase's check that writes nothing, or postProcess
template <template <int, class> class Solver>
std::unique_ptr<StepSolver> createSolver(const std::filesystem::path& caseDir,
                                         const io::SphDict& sph, std::ostream& log,
                                         const SetupMode& mode) {
    const auto withDimension = [&]<int Dim>() {
        auto data = loadCase<Dim>(caseDir, sph, mode);
        std::optional<std::string> failure;
        if (!mode.checkOnly && writesCaseFiles(mode.parallel)) {
            // What a killed run left: its staging copies go, and the .pvd lists exactly the
            // time directories there are (a kill between a directory's rename and the .pvd's
            // left the newest one unlisted). In a parallel run rank 0 does it, and says how
            // it went to the others before any of them goes on.
            try {
                io::removeStaleStaging(caseDir);
                io::writePvd(caseDir);
            } catch (const std::exception& e) {
                if (!mode.parallel) {
                    throw;
                }
                failure = e.what();
            }
        }
        if (mode.parallel) {
            if (const auto message = parallel::Communicator().first(failure)) {
                throw core::OutputError(*message);
            }
        }
        return createSolver<Solver, Dim>(std::move(data), log);
    };
    return sph.dimensions == 2 ? withDimension.template operator()<2>()
                               : withDimension.template operator()<3>();
}

} // namespace sluice::solvers
