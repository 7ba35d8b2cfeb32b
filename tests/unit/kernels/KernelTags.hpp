// SPDX-License-Identifier: Apache-2.0
#pragma once
// AllKernels: every kernel of kernels::KernelCatalogue in 2D and 3D as GoogleTest types, so that a
// kernel added to the catalogue is tested by every typed test unchanged (test_Kernels.cpp,
// test_LatticeStability.cpp). Tag<K, D>::Kernel is the kernel type, Tag<K, D>::dim its dimension.

#include "kernels/Kernels.hpp"

#include <gtest/gtest.h>

namespace sluice::kernels::testing {

template <class K, int D>
struct Tag {
    using Kernel = K;
    static constexpr int dim = D;
};

template <class Catalogue2, class Catalogue3>
struct TagsOf;
template <class... K2, class... K3>
struct TagsOf<core::Catalogue<K2...>, core::Catalogue<K3...>> {
    using type = ::testing::Types<Tag<K2, 2>..., Tag<K3, 3>...>;
};

using AllKernels = TagsOf<KernelCatalogue<2>, KernelCatalogue<3>>::type;

} // namespace sluice::kernels::testing
