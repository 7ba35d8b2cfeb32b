// SPDX-License-Identifier: Apache-2.0
#pragma once
// The benchmark scene of ../shared/docs/benchmark-scene.md, shared by the solvers' benchmarks:
// tank x in [-2, 2], y in [0, 3], z in [-0.5, 0.5] m, open at the top, 3 layers of wall
// particles; water x in [-2, -1], y in [0, 2] at rest against the x = -2 wall; cubic lattice
// dx = 1/n with fluid centres dx, 2 dx, ..., L - dx from the walls: (n-1)(2n-1)(n-1) fluid
// particles (n = 30: 49 619; n = 47: 196 788), hydrostatic pressure with the Tait density of
// c0 = 10 sqrt(2 g H) = 62.6 m/s.

#include "models/eos/TaitEquationOfState.hpp"
#include "solvers/common/CaseSetup.hpp"

#include <cmath>
#include <string>

namespace sluice::bench {

inline solvers::CaseData<3> damBreakScene(int n, const std::string& kernel, double hOverDx) {
    const double dx = 1.0 / n, g = 9.81, H = 2.0;
    solvers::CaseData<3> c;
    c.sph.dimensions = 3;
    c.sph.kernel.type = kernel;
    c.sph.kernel.smoothingLengthRatio = hOverDx;
    c.soundSpeed = 10.0 * std::sqrt(2.0 * g * H);
    c.sph.time.fixedDeltaT = 0.4 * dx / c.soundSpeed;
    c.sph.time.endTime = 1.0;
    c.fluid.gravity = Eigen::Vector3d(0.0, -g, 0.0);
    c.particleSpacing = dx;
    c.soundSpeedReason = "benchmark scene";
    const eos::TaitEquationOfState tait(1000.0, c.soundSpeed, 7.0);
    auto& set = c.start.particles;
    const int layers = 3;
    std::int64_t id = 0;
    // Lattice i, j, k: x = -2 + i dx, y = j dx, z = -0.5 + k dx.
    for (int k = -layers + 1; k <= n + layers - 1; ++k) {
        for (int j = -layers + 1; j <= 3 * n; ++j) {
            for (int i = -layers + 1; i <= 4 * n + layers - 1; ++i) {
                const Eigen::Vector3d x(-2.0 + i * dx, j * dx, -0.5 + k * dx);
                const bool wall = i <= 0 || i >= 4 * n || j <= 0 || k <= 0 || k >= n;
                const bool water =
                    i >= 1 && i <= n - 1 && j >= 1 && j <= 2 * n - 1 && k >= 1 && k <= n - 1;
                if (wall) {
                    set.add(x, Eigen::Vector3d::Zero(), 1000.0, 0.0, 1000.0 * dx * dx * dx,
                            particles::Kind::wall, id++);
                } else if (water) {
                    const double p = 1000.0 * g * (H - x.y());
                    const double rho = tait.density(p);
                    set.add(x, Eigen::Vector3d::Zero(), rho, p, rho * dx * dx * dx,
                            particles::Kind::fluid, id++);
                }
            }
        }
    }
    return c;
}

} // namespace sluice::bench
