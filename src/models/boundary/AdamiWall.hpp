// SPDX-License-Identifier: Apache-2.0
#pragma once
// Generalised wall boundary condition of Adami, Hu & Adams (2012): each wall particle w takes
// the pressure that keeps the fluid next to it in balance, extrapolated from its fluid
// neighbours f, and a no-slip velocity mirrored through the wall:
//
//   p~_w = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ] / sum_f W_wf       [Pa]
//   p_w = max( p~_w, -max(min_f P_f, 0) - p_bg ),   P = p + p_bg                     [Pa]
//   rho_w = Tait density of p_w (Eq. 3-12 inverted)                                [kg/m^3]
//   v_w^visc = 2 v_w - sum_f v_f W_wf / sum_f W_wf                                  [m/s]
//
// r_wf = r_w - r_f, g gravity, a_w the wall's acceleration (zero for fixed and constant-speed
// walls). A wall particle with no fluid neighbour keeps p = 0, rho = rho0. Walls need as many
// layers as the kernel's support covers (3 for support 2h at h/dx = 1.3).
//
// The second line: a wall never pulls its fluid. The pair term between fluid particle f and wall
// particle w carries P_f / rho_f^2 + P_w / rho_w^2 (P the absolute pressure, p_bg the
// background pressure of the momentum equation); it draws f into the wall when that is
// negative. The extrapolation p~_w makes it so where the water's surface meets a wall (the
// gravity term is negative for the wall particles above the water's level) and where the fluid is
// in tension. So P_w is held at -min_f P_f or above (f within the support) while every P_f is
// positive, which keeps the hydrostatic extrapolation above a resting surface, whose pairs
// balance, and at zero or above once a neighbour is in tension. Unbounded, the dam break of
// tutorials/wcsph/damBreak2D at h/dx 2 and a/dx 100 leaked through its back wall at t = 0.150 s:
// a particle of the column's top corner slid into the wall from t = 0.06 s and ran down inside
// its first layer (doc/theory.md §7.2). Holding P_w at zero or above instead cured that but moved
// the 3D tank at rest at 1.47 % of sqrt(gH). IISPH's walls are held at zero or above
// (extrapolateWallPressure.hpp), where the fluid's pressure is too. The wallPressure sensor
// reads p~_w, the fluid's pressure at the wall.
//
// Example specification (system/sphDict):
//   boundary:
//     type: adami
//
// Reference: S. Adami, X.Y. Hu, N.A. Adams (2012), A generalized wall boundary condition for
// smoothed particle hydrodynamics, J. Comput. Phys. 231:7057-7075.

#include "models/boundary/WallTreatment.hpp"

#include <algorithm>
#include <limits>

namespace sluice::models {

/// Adami's extrapolated wall pressure [sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf] /
/// sum_f W_wf from its sums (`gravityTerm` the second one), 0 with no fluid near [Pa]. The one
/// place of this equation: the wall treatment, IISPH's walls and the wallPressure sensors.
inline double adamiPressure(double sumPW, double gravityTerm, double sumW) {
    return sumW > 0.0 ? (sumPW + gravityTerm) / sumW : 0.0;
}

/// The wall pressure that pulls none of its fluid neighbours, max(p~_w, -max(min_f P_f, 0) -
/// p_bg), from the extrapolation p~_w, the smallest gauge pressure of the fluid within the
/// support and the background pressure p_bg (see above) [Pa].
inline double pushingWallPressure(double extrapolated, double smallestFluidPressure,
                                  double background) {
    return std::max(extrapolated, -std::max(smallestFluidPressure + background, 0.0) - background);
}

/// Adami's no-slip wall velocity 2 u_w - sum_f W_wf v_f / sum_f W_wf from u_w, sum_f W_wf v_f
/// and sum_f W_wf: the fluid's velocity mirrored through the wall (u_w with no fluid near).
/// (The implicit viscous solve applies the same mirror as an operator on v^{n+1}.)
template <class Vec>
Vec adamiVelocity(const Vec& wallVelocity, const Vec& sumWv, double sumW) {
    return sumW > 0.0 ? Vec(2.0 * wallVelocity - sumWv / sumW) : wallVelocity;
}

/// The kernel-weighted sums of Adami's extrapolation for wall particle w over its fluid
/// neighbours f: sum W_wf, sum p_f W_wf, sum rho_f r_wf W_wf and sum v_f W_wf (v_f from
/// `velocity`, the fluid's entries of WallState::viscousVelocity).
template <int Dim>
struct AdamiSums {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    double W = 0.0;
    double pressure = 0.0;
    Vec densityOffset = Vec::Zero();
    Vec velocity = Vec::Zero();
    /// min_f p_f over the fluid within the support (infinity where there is none)
    double smallestPressure = std::numeric_limits<double>::infinity();

    /// p_w of a wall that does not accelerate (0 where no fluid is near).
    double wallPressure(const Vec& gravity) const {
        return adamiPressure(pressure, gravity.dot(densityOffset), W);
    }
};

template <int Dim, class Kernel>
AdamiSums<Dim>
adamiSums(const particles::ParticleSet<Dim>& set, const particles::NeighbourSearch<Dim>& search,
          const Kernel& W, const std::vector<double>& pressure,
          const std::vector<Eigen::Matrix<double, Dim, 1>>& velocity, std::size_t w) {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    AdamiSums<Dim> s;
    for (const auto f : search.neighbours(w)) {
        if (set.kindOf(f) != particles::Kind::fluid) {
            continue;
        }
        const Vec rwf = search.separation(set.position[w], set.position[f]);
        const double Wwf = W.W(rwf.norm());
        s.W += Wwf;
        s.pressure += pressure[f] * Wwf;
        s.densityOffset += (set.density[f] * Wwf) * rwf;
        s.velocity += Wwf * velocity[f];
        if (Wwf > 0.0) { // within the support (a Verlet list holds pairs beyond it)
            s.smallestPressure = std::min(s.smallestPressure, pressure[f]);
        }
    }
    return s;
}

template <int Dim, class Kernel>
class AdamiWall final : public WallTreatment<Dim, Kernel> {
public:
    static constexpr const char* name = "adami";

    void update(WallState<Dim>& s, const Kernel& W) const override {
        auto& set = s.particles;
        const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t w = 0; w < n; ++w) {
            if (set.kindOf(w) == particles::Kind::fluid) {
                continue;
            }
            const auto sums = adamiSums(set, s.search, W, set.pressure, s.viscousVelocity,
                                        static_cast<std::size_t>(w));
            if (sums.W > 0.0) {
                using Vec = Eigen::Matrix<double, Dim, 1>;
                const Vec g = s.acceleration ? Vec(s.gravity - (*s.acceleration)[w]) : s.gravity;
                const double p = pushingWallPressure(sums.wallPressure(g), sums.smallestPressure,
                                                     s.eos.backgroundPressure());
                set.pressure[w] = p;
                set.density[w] = s.eos.density(p);
                s.viscousVelocity[w] = adamiVelocity(set.velocity[w], sums.velocity, sums.W);
            } else {
                set.pressure[w] = 0.0;
                set.density[w] = s.eos.restDensity();
                s.viscousVelocity[w] = set.velocity[w];
            }
        }
    }
};

} // namespace sluice::models
