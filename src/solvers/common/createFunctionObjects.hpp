// SPDX-License-Identifier: Apache-2.0
#pragma once
// The function objects of a case (postprocessing/FunctionObjects.hpp), with what they use of a
// solver: its kernel, the fluid's constants and its pair term (for forces). Nothing when
// system/sphDict lists no `functions:` (or the case has no sphDict file, as in benchmarks);
// with checkOnly (checkCase) the objects are built and checked, and write nothing; for
// postProcess only the one it names is kept, writing into postProcessing/<name>/<firstTime>/.

#include "io/FluidProperties.hpp"
#include "postprocessing/FunctionObjects.hpp"
#include "solvers/common/CaseSetup.hpp"
#include "solvers/common/ParallelParticles.hpp"

#include <memory>

namespace sluice::solvers {

template <int Dim, class Kernel>
std::unique_ptr<postprocessing::FunctionObjects<Dim>>
createFunctionObjects(const CaseData<Dim>& data, const Kernel& W,
                      const std::optional<particles::PeriodicDomain<Dim>>& domain,
                      typename postprocessing::Physics<Dim>::PairAccelerationFunction pair) {
    if (!data.sph.dictionary) {
        return nullptr;
    }
    postprocessing::Physics<Dim> p;
    p.W = [W](double r) { return W.W(r); };
    p.F = [W](double r) { return W.F(r); };
    p.supportRadius = W.supportRadius();
    p.dx = data.particleSpacing;
    p.rho0 = data.fluid.density;
    p.gravity = data.fluid.gravity.template head<Dim>();
    p.pairAcceleration = std::move(pair);
    auto functions = std::make_unique<postprocessing::FunctionObjects<Dim>>(
        data.sph.section("functions"), data.start.time, data.start.extras.regions, std::move(p),
        domain);
    if (data.postProcess) {
        functions->openForPostProcess(data.postProcess->function, data.caseDir,
                                      data.postProcess->firstTime, data.postProcess->append);
        return functions;
    }
    if (functions->empty()) {
        return nullptr;
    }
    if (!data.checkOnly && writesCaseFiles(data.parallel)) {
        functions->open(data.caseDir, data.start.time, data.restarted);
    }
    return functions;
}

} // namespace sluice::solvers
