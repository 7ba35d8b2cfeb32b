#pragma once
// createSolver: builds a solver class template Solver<Dim, Kernel> for a case, with the
// dimension and the kernel of its system/sphDict, so that every pair loop is compiled for them.
// Each solver's create function (createWcsphSolver, createIisphSolver) is this with its class.

#include "kernels/Kernels.hpp"
#include "solvers/common/CaseSetup.hpp"
#include "solvers/common/StepSolver.hpp"

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <stdexcept>

namespace sluice::solvers {

template <template <int, class> class Solver, int Dim>
std::unique_ptr<StepSolver> createSolver(CaseData<Dim> data, std::ostream& log) {
    switch (kernels::kernelTypeFromName(data.sph.kernel.type)) {
    case kernels::KernelType::cubicSpline:
        return std::make_unique<Solver<Dim, kernels::CubicSpline<Dim>>>(std::move(data), log);
    case kernels::KernelType::wendlandC2:
        return std::make_unique<Solver<Dim, kernels::WendlandC2<Dim>>>(std::move(data), log);
    case kernels::KernelType::quinticSpline:
        return std::make_unique<Solver<Dim, kernels::QuinticSpline<Dim>>>(std::move(data), log);
    }
    throw std::logic_error("unhandled kernel type");
}

template <template <int, class> class Solver>
std::unique_ptr<StepSolver> createSolver(const std::filesystem::path& caseDir,
                                         const io::SphDict& sph, std::ostream& log) {
    if (sph.dimensions == 2) {
        return createSolver<Solver, 2>(loadCase<2>(caseDir, sph), log);
    }
    return createSolver<Solver, 3>(loadCase<3>(caseDir, sph), log);
}

} // namespace sluice::solvers
