// SPDX-License-Identifier: Apache-2.0
#include "ParallelParticles.hpp"

#include "core/Dictionary.hpp"

namespace sluice::solvers {

DecomposeSettings DecomposeSettings::read(const std::filesystem::path& caseDir) {
    DecomposeSettings s;
    const auto file = caseDir / "system" / "decomposeDict";
    if (!std::filesystem::exists(file)) {
        return s;
    }
    const auto dict = core::Dictionary::fromFile(file);
    dict.warnUnknownKeys({"method", "maxImbalance", "numberOfSubdomains"});
    if (dict.has("numberOfSubdomains")) {
        s.subdomains = dict.get<int>("numberOfSubdomains", core::positive<int>());
    }
    s.method = dict.getChoiceOr("method", {"rcb", "rib", "hsfc"}, s.method);
    s.maxImbalance =
        dict.getOr<double>("maxImbalance", s.maxImbalance,
                           {[](const double& v) { return v >= 1.0; }, "a number of at least 1"});
    s.file = "system/decomposeDict";
    return s;
}

} // namespace sluice::solvers
