#pragma once
// Kernel selection by name. The kernel and the dimension are template parameters of every hot
// loop; visitKernel() turns the names in system/sphDict into those types once, at start-up.
//
//   kernels::visitKernel(kernels::kernelTypeFromName("wendlandC2"), 2, h,
//                        [&](const auto& W) { solver.run(W); });

#include "kernels/CubicSpline.hpp"
#include "kernels/QuinticSpline.hpp"
#include "kernels/WendlandC2.hpp"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sluice::kernels {

enum class KernelType { cubicSpline, wendlandC2, quinticSpline };

/// The names a user may write under kernel.type, in the order of KernelType.
inline std::vector<std::string> kernelNames() {
    return {"cubicSpline", "wendlandC2", "quinticSpline"};
}

/// Throws std::invalid_argument for an unknown name (callers use Dictionary::getChoice first).
inline KernelType kernelTypeFromName(const std::string& name) {
    const auto names = kernelNames();
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == name) {
            return static_cast<KernelType>(i);
        }
    }
    throw std::invalid_argument("unknown kernel '" + name + "'");
}

/// Support radius / h of a kernel type.
inline double supportFactor(KernelType type) {
    return type == KernelType::quinticSpline ? QuinticSpline<2>::supportFactor
                                             : CubicSpline<2>::supportFactor;
}

/// Calls f(kernel) with the kernel object of `type` in `dimensions` (2 or 3) and smoothing length
/// h.
template <class F>
decltype(auto) visitKernel(KernelType type, int dimensions, double h, F&& f) {
    const auto inDimension = [&]<int Dim>() -> decltype(auto) {
        switch (type) {
        case KernelType::cubicSpline:
            return std::forward<F>(f)(CubicSpline<Dim>(h));
        case KernelType::wendlandC2:
            return std::forward<F>(f)(WendlandC2<Dim>(h));
        case KernelType::quinticSpline:
            return std::forward<F>(f)(QuinticSpline<Dim>(h));
        }
        throw std::logic_error("unhandled kernel type");
    };
    if (dimensions == 2) {
        return inDimension.template operator()<2>();
    }
    if (dimensions == 3) {
        return inDimension.template operator()<3>();
    }
    throw std::invalid_argument("kernels are defined in 2 and 3 dimensions");
}

} // namespace sluice::kernels
