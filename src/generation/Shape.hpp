// SPDX-License-Identifier: Apache-2.0
#pragma once
// Shape: a region of space that particleGen fills with lattice sites. Each shape reads its own
// sub-dictionary of system/particleDict; shapes are chosen by name through ShapeCatalogue
// (Shapes.hpp).

#include "core/Dictionary.hpp"

#include <Eigen/Geometry>

namespace sluice::generation {

class Shape {
public:
    virtual ~Shape() = default;
    /// Whether the lattice site x (3 components, z = 0 in 2D) belongs to the shape.
    virtual bool contains(const Eigen::Vector3d& x) const = 0;
    /// A box holding every site the shape contains.
    virtual Eigen::AlignedBox3d bounds() const = 0;
};

/// Reads `min` and `max` of a box-like dictionary, checking min < max in every direction.
Eigen::AlignedBox3d readBox(const core::Dictionary& dict, int dimensions);

/// Refuses a shape used in the wrong dimension, with the shape to use instead.
void requireDimensions(const core::Dictionary& dict, int dimensions, int needed,
                       const std::string& shape, const std::string& alternative);

} // namespace sluice::generation
