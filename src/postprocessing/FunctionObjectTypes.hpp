// SPDX-License-Identifier: Apache-2.0
#pragma once
// The function-object catalogue: every `type:` an entry of `functions:` in system/sphDict may
// name, each built from its Setup. Adding a function object is its file plus one entry here (the
// list is alphabetical, as messages list it).

#include "core/Catalogue.hpp"
#include "postprocessing/Forces.hpp"
#include "postprocessing/FreeSurfaceGauge.hpp"
#include "postprocessing/Probes.hpp"
#include "postprocessing/Summary.hpp"
#include "postprocessing/SurgeFront.hpp"
#include "postprocessing/WallPressure.hpp"

namespace sluice::postprocessing {

template <int Dim>
using FunctionObjectCatalogue = core::Catalogue<Forces<Dim>, FreeSurfaceGauge<Dim>, Probes<Dim>,
                                                Summary<Dim>, SurgeFront<Dim>, WallPressure<Dim>>;

} // namespace sluice::postprocessing
