// SPDX-License-Identifier: Apache-2.0
#pragma once
// surgeFront: how far the fluid has reached along a direction, the front of a dam-break surge:
// the largest coordinate along `direction` of the particles of the largest connected body of
// fluid, plus dx/2 (a particle stands for its lattice cell). Two fluid particles are connected
// when they are closer than `connectionDistance` (default 2 dx), so splash drops thrown ahead
// of the surge do not count. One file, front.dat: the front, and the share of the fluid
// particles in the body it was taken from.
//
// Example specification (system/sphDict):
//   functions:
//     front:
//       type: surgeFront
//       direction: [1, 0]          # default: +x
//       connectionDistance: 0.02   # [m], at most the kernel support; default 2 dx
//       writeInterval: 0.005

#include "postprocessing/FunctionObject.hpp"

#include <limits>
#include <numeric>

namespace sluice::postprocessing {

template <int Dim>
class SurgeFront final : public FunctionObject<Dim> {
public:
    static constexpr const char* name = "surgeFront";
    using Vec = Eigen::Matrix<double, Dim, 1>;

    explicit SurgeFront(const Setup<Dim>& s) {
        s.dict.warnUnknownKeys({"type", "writeInterval", "direction", "connectionDistance"});
        direction_ =
            s.dict.getVectorOr("direction", Dim, Eigen::Vector3d::UnitX()).template head<Dim>();
        if (direction_.norm() == 0.0) {
            s.dict.fail("direction", "a vector that is not zero");
        }
        direction_.normalize();
        connection_ = s.dict.template getOr<double>("connectionDistance", 2.0 * s.physics.dx,
                                                    core::positive<double>());
        if (connection_ > s.physics.supportRadius) {
            s.dict.failWith("connectionDistance", "expected at most the kernel support " +
                                                      core::formatNumber(s.physics.supportRadius) +
                                                      " m, found " +
                                                      core::formatNumber(connection_));
        }
    }

    std::vector<Quantity> quantities() const override {
        return {
            {"front",
             {"Front of the largest connected fluid body along " + describePoint<Dim>(direction_)},
             {"front", "bodyShare"}}};
    }

    std::vector<std::vector<double>> evaluate(const FieldContext<Dim>& c) const override {
        const auto& set = c.set;
        const std::size_t n = set.size();
        // Union-find over the fluid pairs closer than the connection distance.
        std::vector<std::size_t> parent(n);
        std::iota(parent.begin(), parent.end(), std::size_t{0});
        const auto root = [&](std::size_t i) {
            while (parent[i] != i) {
                parent[i] = parent[parent[i]];
                i = parent[i];
            }
            return i;
        };
        const double connection2 = connection_ * connection_;
        std::size_t fluid = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (set.kindOf(i) != particles::Kind::fluid) {
                continue;
            }
            ++fluid;
            c.search.forEachNeighbourOf(set.position[i], set.position, [&](std::size_t j) {
                if (j < i && set.kindOf(j) == particles::Kind::fluid &&
                    c.search.separation(set.position[i], set.position[j]).squaredNorm() <
                        connection2) {
                    parent[root(i)] = root(j);
                }
            });
        }
        if (fluid == 0) {
            return {{std::numeric_limits<double>::quiet_NaN(), 0.0}};
        }
        std::vector<std::size_t> size(n, 0);
        std::size_t largest = 0, largestRoot = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (set.kindOf(i) == particles::Kind::fluid && ++size[root(i)] > largest) {
                largest = size[root(i)];
                largestRoot = root(i);
            }
        }
        double front = -std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < n; ++i) {
            if (set.kindOf(i) == particles::Kind::fluid && root(i) == largestRoot) {
                front = std::max(front, set.position[i].dot(direction_));
            }
        }
        return {{front + 0.5 * c.physics.dx,
                 static_cast<double>(largest) / static_cast<double>(fluid)}};
    }

private:
    Vec direction_;
    double connection_;
};

} // namespace sluice::postprocessing
