#pragma once
// The wall treatments by name, for boundary.type (see WallTreatment.hpp).

#include "models/boundary/AdamiWall.hpp"
#include "models/boundary/DynamicBoundary.hpp"

namespace sluice::models {

/// Every wall treatment, by name.
template <int Dim, class Kernel>
const WallTreatmentRegistry<Dim, Kernel>& wallTreatments();

template <int Dim, class Kernel>
const WallTreatmentRegistry<Dim, Kernel>& wallTreatments() {
    static const WallTreatmentRegistry<Dim, Kernel> registry = [] {
        WallTreatmentRegistry<Dim, Kernel> r("boundary type");
        r.add("adami", [] { return std::make_unique<AdamiWall<Dim, Kernel>>(); });
        r.add("dynamic", [] { return std::make_unique<DynamicBoundary<Dim, Kernel>>(); });
        return r;
    }();
    return registry;
}

} // namespace sluice::models
