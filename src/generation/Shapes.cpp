// SPDX-License-Identifier: Apache-2.0
#include "generation/Shape.hpp"

#include "core/InputError.hpp"

namespace sluice::generation {

Eigen::AlignedBox3d readBox(const core::Dictionary& dict, int dimensions) {
    const Eigen::Vector3d min = dict.getVector("min", dimensions);
    const Eigen::Vector3d max = dict.getVector("max", dimensions);
    for (int k = 0; k < dimensions; ++k) {
        if (!(min[k] < max[k])) {
            dict.failWith("max", "expected min below max in every direction, found min " +
                                     dict.found("min") + " and max " + dict.found("max"));
        }
    }
    return {min, max};
}

void requireDimensions(const core::Dictionary& dict, int dimensions, int needed,
                       const std::string& shape, const std::string& alternative) {
    if (dimensions != needed) {
        throw core::InputError(dict.file(), dict.line(), dict.path(),
                               shape + " is a " + std::to_string(needed) +
                                   "D shape and this is a " + std::to_string(dimensions) +
                                   "D case; use " + alternative);
    }
}

} // namespace sluice::generation
