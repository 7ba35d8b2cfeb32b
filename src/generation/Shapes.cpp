#include "generation/Box.hpp"
#include "generation/BoxWalls.hpp"
#include "generation/Circle.hpp"
#include "generation/Cylinder.hpp"
#include "generation/Sphere.hpp"

namespace sluice::generation {

namespace {
template <class S>
ShapeRegistry::Factory factory() {
    return [](const core::Dictionary& d, int dim, double dx) {
        return std::make_unique<S>(d, dim, dx);
    };
}
} // namespace

const ShapeRegistry& shapeRegistry() {
    static const ShapeRegistry registry = [] {
        ShapeRegistry r("shape");
        r.add("box", factory<Box>());
        r.add("boxWalls", factory<BoxWalls>());
        r.add("circle", factory<Circle>());
        r.add("cylinder", factory<Cylinder>());
        r.add("sphere", factory<Sphere>());
        return r;
    }();
    return registry;
}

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
