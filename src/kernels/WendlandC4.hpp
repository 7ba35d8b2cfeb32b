// SPDX-License-Identifier: Apache-2.0
#pragma once
// Wendland C4 kernel (Wendland 1995), support 2h: smoother than C2. Like every Wendland kernel
// it has no pairing instability (Dehnen & Aly 2012), and with many neighbours (h/dx of 1.5
// to 2) it converges better than C2, where the splines clump. doc/theory.md §2.4.
//
//   W(q) = alpha_d (1 - q/2)^6 (35/12 q^2 + 3 q + 1),   0 <= q <= 2,   q = r / h
//   dW/dq = -7/3 alpha_d q (5 q + 2) (1 - q/2)^5
//   alpha_2 = 9 / (4 pi h^2),  alpha_3 = 495 / (256 pi h^3)                    [m^-d]
//
// Example specification (system/sphDict):
//   kernel:
//     type: wendlandC4
//     smoothingLengthRatio: 1.5   # h / dx
//
// References: H. Wendland (1995), Piecewise polynomial, positive definite and compactly
// supported radial functions of minimal degree, Adv. Comput. Math. 4:389-396; W. Dehnen,
// H. Aly (2012), Improving convergence in smoothed particle hydrodynamics simulations without
// pairing instability, Mon. Not. R. Astron. Soc. 425:1068-1082.

#include "kernels/KernelBase.hpp"

#include <cmath>
#include <numbers>

namespace sluice::kernels {

template <int Dim>
class WendlandC4 : public KernelBase<WendlandC4<Dim>> {
    static_assert(Dim == 2 || Dim == 3, "kernels are defined in 2D and 3D");

public:
    static constexpr const char* name = "wendlandC4";
    static constexpr double supportFactor = 2.0; ///< support radius / h

    explicit WendlandC4(double h)
        : KernelBase<WendlandC4<Dim>>(h, Dim == 2
                                             ? 9.0 / (4.0 * std::numbers::pi * h * h)
                                             : 495.0 / (256.0 * std::numbers::pi * h * h * h)) {}

    /// W(r) [m^-d]
    double W(double r) const {
        const double q = r * invH_;
        const double t = positivePart(1.0 - 0.5 * q); // 0 from q = 2 on
        const double t2 = t * t;
        return alpha_ * t2 * t2 * t2 * ((35.0 / 12.0 * q + 3.0) * q + 1.0);
    }

    /// F(r) = (1/r) dW/dr, so that grad_a W_ab = F(r_ab) r_ab; finite at r = 0 [m^-(d+2)]
    double F(double r) const {
        const double q = r * invH_;
        const double t = positivePart(1.0 - 0.5 * q); // 0 from q = 2 on
        const double t2 = t * t;
        return -7.0 / 3.0 * alpha_ * invH_ * invH_ * (5.0 * q + 2.0) * t2 * t2 * t;
    }

private:
    using KernelBase<WendlandC4<Dim>>::alpha_;
    using KernelBase<WendlandC4<Dim>>::invH_;
};

} // namespace sluice::kernels
