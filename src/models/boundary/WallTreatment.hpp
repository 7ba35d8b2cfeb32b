// SPDX-License-Identifier: Apache-2.0
#pragma once
// WallTreatment: how wall particles (kind 1 fixed, kind 2 moving) take part in the fluid's
// equations. Once per step, after the particles moved and the neighbour lists were rebuilt, a
// treatment sets every wall particle's density and gauge pressure (which then enter Eq. 3-13
// like a fluid particle's) and its viscousVelocity (the velocity the viscous terms 3-19/3-20
// see, for no-slip). Wall particles never move with the fluid.
//
// Treatments are chosen by name with boundary.type (WallTreatmentCatalogue in
// WallTreatments.hpp):
//   adami    generalised wall boundary of Adami, Hu & Adams (2012), the WCSPH default
//   dynamic  dynamic boundary particles of Crespo, Gomez-Gesteira & Dalrymple (2007), as in
//            DualSPHysics

#include "models/eos/TaitEquationOfState.hpp"
#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"

#include <vector>

namespace sluice::models {

template <int Dim>
struct WallState {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    particles::ParticleSet<Dim>& particles; ///< walls' density and pressure are set
    /// In: the fluid's entries, the velocity a no-slip wall mirrors; out: the walls' [m/s]
    std::vector<Vec>& viscousVelocity;
    const particles::NeighbourSearch<Dim>& search; ///< lists of the current positions
    const eos::TaitEquationOfState& eos;
    Vec gravity; ///< [m/s^2]
    double dt;   ///< the step being taken [s]
    /// The walls' accelerations (moving walls with a motion law), or nothing: all at rest.
    const std::vector<Vec>* acceleration = nullptr;
};

template <int Dim, class Kernel>
class WallTreatment {
public:
    virtual ~WallTreatment() = default;
    virtual void update(WallState<Dim>& state, const Kernel& W) const = 0;
};

} // namespace sluice::models
