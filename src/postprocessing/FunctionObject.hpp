// SPDX-License-Identifier: Apache-2.0
#pragma once
// FunctionObject: a measurement taken during a run and written as a time series, OpenFOAM's
// function objects for SPH. Listed under `functions:` in system/sphDict, each by a name of the
// user's and a `type`; FunctionObjects.hpp runs them and writes
// postProcessing/<name>/<startTime>/<quantity>.dat. The types (one file each):
//   probes            Probes.hpp            pressure, velocity, density at points
//   wallPressure      WallPressure.hpp      pressure sensors on a wall
//   freeSurfaceGauge  FreeSurfaceGauge.hpp  water-surface elevation along vertical lines
//   surgeFront        SurgeFront.hpp        the front of the connected fluid along a direction
//   forces            Forces.hpp            pressure and viscous force on a wall region
//   summary           Summary.hpp           kinetic energy, mass, density error, particle count

#include "core/Dictionary.hpp"
#include "io/ParticleFile.hpp"
#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace sluice::postprocessing {

/// What a function object may use of the solver: the kernel, the fluid's constants and the
/// models the forces need.
template <int Dim>
struct Physics {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    std::function<double(double)> W; ///< kernel W(r) [1/m^d]
    std::function<double(double)> F; ///< kernel gradient factor: grad_a W_ab = F(r) r_ab
    double supportRadius = 0.0;      ///< [m]
    double dx = 0.0;                 ///< particle spacing [m]
    double rho0 = 1000.0;            ///< [kg/m^3]
    Vec gravity = Vec::Zero();       ///< [m/s^2]
    /// The acceleration of a fluid particle from one neighbour, as the solver's pair loop
    /// computes it, in two parts (for forces).
    struct PairAcceleration {
        Vec pressure = Vec::Zero();
        Vec viscous = Vec::Zero();
    };
    using PairAccelerationFunction =
        std::function<PairAcceleration(std::size_t fluid, std::size_t neighbour)>;
    PairAccelerationFunction pairAcceleration; ///< the solver's; forces refuses to run without
};

/// The state a function object measures: the particles, a cell list of their positions (for
/// point queries: NeighbourSearch::forEachNeighbourOf, radius the kernel support) and physics.
template <int Dim>
struct FieldContext {
    const particles::ParticleSet<Dim>& set;
    const particles::NeighbourSearch<Dim>& search;
    const Physics<Dim>& physics;
    double removedMass = 0.0; ///< of the fluid particles removed since t = 0 [kg (2D: kg/m)]
    /// The particles whose terms an object that sums over particles adds: a parallel rank's
    /// own (the first `owned`; the rest are ghosts, which their owners add), or all.
    std::size_t owned = std::numeric_limits<std::size_t>::max();
};

/// One output file: its name (without .dat), `#` lines above the column names, the columns
/// after the time.
struct Quantity {
    std::string name;
    std::vector<std::string> header;
    std::vector<std::string> columns;
};

/// What a function object is built from: its dictionary (errors name its lines), the case's
/// dimension, particle spacing, regions and physics.
template <int Dim>
struct Setup {
    const core::Dictionary& dict;
    const std::vector<io::RegionRange>& regions;
    const Physics<Dim>& physics;
};

template <int Dim>
class FunctionObject {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;
    virtual ~FunctionObject() = default;
    /// The files this writes, in the order of evaluate()'s rows.
    virtual std::vector<Quantity> quantities() const = 0;
    /// One row per quantity (the values after the time).
    virtual std::vector<std::vector<double>> evaluate(const FieldContext<Dim>& c) const = 0;
    /// Whether evaluate() queries FieldContext::search (which is then built for it).
    virtual bool needsSearch() const { return true; }
    /// Whether its rows are sums of terms of single particles (of FieldContext::owned), so that
    /// a parallel run adds each rank's instead of gathering the particles.
    virtual bool sumsOverParticles() const { return false; }
};

/// "(x y z)" of a point, for headers (z = 0 in 2D).
template <int Dim>
std::string describePoint(const Eigen::Matrix<double, Dim, 1>& p) {
    std::string s = "(";
    for (int k = 0; k < 3; ++k) {
        s += (k ? " " : "") + core::formatNumber(k < Dim ? p[k] : 0.0);
    }
    return s + ")";
}

/// The column names of a vector quantity: name_x name_y name_z (three in 2D too, as the
/// particle files write vectors; z = 0).
inline void addVectorColumns(std::vector<std::string>& columns, const std::string& name) {
    for (const char* axis : {"_x", "_y", "_z"}) {
        columns.push_back(name + axis);
    }
}

/// Appends the three components of v (z = 0 in 2D) to a row.
template <int Dim>
void appendVector(std::vector<double>& row, const Eigen::Matrix<double, Dim, 1>& v) {
    for (int k = 0; k < 3; ++k) {
        row.push_back(k < Dim ? v[k] : 0.0);
    }
}

/// The points of a `points:` list, each a Dim-vector.
template <int Dim>
std::vector<Eigen::Matrix<double, Dim, 1>> readPoints(const core::Dictionary& dict,
                                                      const std::string& key) {
    std::vector<Eigen::Matrix<double, Dim, 1>> points;
    for (const auto& p : dict.getVectorList(key, Dim)) {
        points.push_back(p.template head<Dim>());
    }
    if (points.empty()) {
        dict.failWith(key, "expected at least one point, found an empty list");
    }
    return points;
}

} // namespace sluice::postprocessing
