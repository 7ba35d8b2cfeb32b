// SPDX-License-Identifier: Apache-2.0
#pragma once
// The equation-of-state catalogue, for equationOfState.model of system/sphDict (WCSPH): adding
// an equation of state is its file plus one entry here. Today the one model is Tait's (seed
// Eq. 3-12, doc/theory.md §4.1), whose keys SphDict reads for the solver and for particleGen's
// hydrostatic start.

#include "core/Catalogue.hpp"
#include "models/eos/TaitEquationOfState.hpp"

namespace sluice::eos {

using EquationOfStateCatalogue = core::Catalogue<TaitEquationOfState>;

} // namespace sluice::eos
