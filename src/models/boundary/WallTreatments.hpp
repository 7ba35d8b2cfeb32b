// SPDX-License-Identifier: Apache-2.0
#pragma once
// The wall-treatment catalogue, for boundary.type (see WallTreatment.hpp): adding a treatment
// is its file plus one entry here.

#include "core/Catalogue.hpp"
#include "models/boundary/AdamiWall.hpp"
#include "models/boundary/DynamicBoundary.hpp"

namespace sluice::models {

template <int Dim, class Kernel>
using WallTreatmentCatalogue =
    core::Catalogue<AdamiWall<Dim, Kernel>, DynamicBoundary<Dim, Kernel>>;

} // namespace sluice::models
