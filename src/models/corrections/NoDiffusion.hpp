// SPDX-License-Identifier: Apache-2.0
#pragma once
// densityDiffusion.model: none: the continuity equation 3-10 alone, no density diffusion.
//
// Example specification (system/sphDict):
//   densityDiffusion:
//     model: none

namespace sluice::models {

struct NoDiffusion {
    static constexpr const char* name = "none";
};

} // namespace sluice::models
