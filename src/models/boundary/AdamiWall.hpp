#pragma once
// Generalised wall boundary condition of Adami, Hu & Adams (2012): each wall particle w takes
// the pressure that keeps the fluid next to it in balance, extrapolated from its fluid
// neighbours f, and a no-slip velocity mirrored through the wall:
//
//   p_w = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ] / sum_f W_wf        [Pa]
//   rho_w = Tait density of p_w (Eq. 3-12 inverted)                                [kg/m^3]
//   v_w^visc = 2 v_w - sum_f v_f W_wf / sum_f W_wf                                  [m/s]
//
// r_wf = r_w - r_f, g gravity, a_w the wall's acceleration (zero for fixed and constant-speed
// walls). A wall particle with no fluid neighbour keeps p = 0, rho = rho0. Walls need as many
// layers as the kernel's support covers (3 for support 2h at h/dx = 1.3).
//
// Example specification (system/sphDict):
//   boundary:
//     type: adami
//
// Reference: S. Adami, X.Y. Hu, N.A. Adams (2012), A generalized wall boundary condition for
// smoothed particle hydrodynamics, J. Comput. Phys. 231:7057-7075.

#include "models/boundary/WallTreatment.hpp"

namespace sluice::models {

template <int Dim, class Kernel>
class AdamiWall final : public WallTreatment<Dim, Kernel> {
public:
    void update(WallState<Dim>& s, const Kernel& W) const override {
        using Vec = Eigen::Matrix<double, Dim, 1>;
        auto& set = s.particles;
        const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t w = 0; w < n; ++w) {
            if (set.kindOf(w) == particles::Kind::fluid) {
                continue;
            }
            double sumW = 0.0;
            double sumP = 0.0;
            Vec sumRhoR = Vec::Zero();
            Vec sumV = Vec::Zero();
            for (const auto f : s.search.neighbours(w)) {
                if (set.kindOf(f) != particles::Kind::fluid) {
                    continue;
                }
                const Vec rwf = s.search.separation(set.position[w], set.position[f]);
                const double Wwf = W.W(rwf.norm());
                sumW += Wwf;
                sumP += set.pressure[f] * Wwf;
                sumRhoR += (set.density[f] * Wwf) * rwf;
                sumV += Wwf * set.velocity[f];
            }
            if (sumW > 0.0) {
                const double p = (sumP + s.gravity.dot(sumRhoR)) / sumW;
                set.pressure[w] = p;
                set.density[w] = s.eos.density(p);
                s.viscousVelocity[w] = 2.0 * set.velocity[w] - sumV / sumW;
            } else {
                set.pressure[w] = 0.0;
                set.density[w] = s.eos.restDensity();
                s.viscousVelocity[w] = set.velocity[w];
            }
        }
    }
};

} // namespace sluice::models
