// SPDX-License-Identifier: Apache-2.0
#pragma once
// Wendland C2 kernel (Wendland 1995), support 2h: the project's default kernel. doc/theory.md §2.2.
//
//   W(q) = alpha_d (1 - q/2)^4 (2q + 1),   0 <= q <= 2,   q = r / h
//   dW/dq = -5 alpha_d q (1 - q/2)^3
//   alpha_2 = 7 / (4 pi h^2),  alpha_3 = 21 / (16 pi h^3)                       [m^-d]
//
// Example specification (system/sphDict):
//   kernel:
//     type: wendlandC2
//     smoothingLengthRatio: 1.3   # h / dx
//
// Reference: H. Wendland (1995), Piecewise polynomial, positive definite and compactly supported
// radial functions of minimal degree, Adv. Comput. Math. 4:389-396.

#include "kernels/KernelBase.hpp"

#include <cmath>
#include <numbers>

namespace sluice::kernels {

template <int Dim>
class WendlandC2 : public KernelBase<WendlandC2<Dim>> {
    static_assert(Dim == 2 || Dim == 3, "kernels are defined in 2D and 3D");

public:
    static constexpr const char* name = "wendlandC2";
    static constexpr double supportFactor = 2.0; ///< support radius / h

    explicit WendlandC2(double h)
        : KernelBase<WendlandC2<Dim>>(h, Dim == 2 ? 7.0 / (4.0 * std::numbers::pi * h * h)
                                                  : 21.0 / (16.0 * std::numbers::pi * h * h * h)) {}

    /// W(r) [m^-d]
    double W(double r) const {
        const double q = r * invH_;
        const double t = positivePart(1.0 - 0.5 * q); // 0 from q = 2 on
        const double t2 = t * t;
        return alpha_ * t2 * t2 * (2.0 * q + 1.0);
    }

    /// F(r) = (1/r) dW/dr, so that grad_a W_ab = F(r_ab) r_ab; finite at r = 0 [m^-(d+2)]
    double F(double r) const {
        const double q = r * invH_;
        const double t = positivePart(1.0 - 0.5 * q); // 0 from q = 2 on
        return -5.0 * alpha_ * invH_ * invH_ * t * t * t;
    }

private:
    using KernelBase<WendlandC2<Dim>>::alpha_;
    using KernelBase<WendlandC2<Dim>>::invH_;
};

} // namespace sluice::kernels
