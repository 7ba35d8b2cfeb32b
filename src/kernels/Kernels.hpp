// SPDX-License-Identifier: Apache-2.0
#pragma once
// The kernel catalogue: one list of kernel types drives the names a user may write under
// kernel.type (with did-you-mean), their support radii, and the dispatch from the name to the
// type, done once at start-up, so that every pair loop is compiled for the kernel chosen.
// Adding a kernel is its file plus one entry in KernelCatalogue.
//
//   kernels::withKernel<2>("wendlandC2", h, [&](const auto& W) { solver.run(W); });

#include "core/Catalogue.hpp"
#include "kernels/CubicSpline.hpp"
#include "kernels/QuinticSpline.hpp"
#include "kernels/WendlandC2.hpp"
#include "kernels/WendlandC4.hpp"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sluice::kernels {

/// Every kernel, in `Dim` dimensions.
template <int Dim>
using KernelCatalogue =
    core::Catalogue<CubicSpline<Dim>, WendlandC2<Dim>, QuinticSpline<Dim>, WendlandC4<Dim>>;

/// The names a user may write under kernel.type.
inline std::vector<std::string> kernelNames() {
    return KernelCatalogue<2>::names();
}

/// Support radius / h of the kernel called `name`.
inline double supportFactor(const std::string& name) {
    return KernelCatalogue<2>::visit(name, []<class K>() { return K::supportFactor; });
}

/// Returns f(kernel) with the kernel object called `name` in `Dim` dimensions and smoothing
/// length h; an unknown name throws core::UnknownNameError.
template <int Dim, class F>
decltype(auto) withKernel(const std::string& name, double h, F&& f) {
    return KernelCatalogue<Dim>::visit(name, [&]<class K>() -> decltype(auto) { return f(K(h)); });
}

} // namespace sluice::kernels
