// SPDX-License-Identifier: Apache-2.0
#pragma once
// Cubic B-spline kernel (Monaghan & Lattanzio 1985), support 2h. doc/theory.md §2.1.
//
//   W(q) = alpha_d * { 1 - 3/2 q^2 + 3/4 q^3   0 <= q < 1
//                    { 1/4 (2 - q)^3           1 <= q < 2
//                    { 0                       q >= 2,          q = r / h
//   alpha_2 = 10 / (7 pi h^2),  alpha_3 = 1 / (pi h^3)                         [m^-d]
//
// Example specification (system/sphDict):
//   kernel:
//     type: cubicSpline
//     smoothingLengthRatio: 1.3   # h / dx
//
// Reference: J.J. Monaghan, J.C. Lattanzio (1985), A refined particle method for astrophysical
// problems, Astron. Astrophys. 149:135-143.

#include "kernels/KernelBase.hpp"

#include <cmath>
#include <numbers>

namespace sluice::kernels {

template <int Dim>
class CubicSpline : public KernelBase<CubicSpline<Dim>> {
    static_assert(Dim == 2 || Dim == 3, "kernels are defined in 2D and 3D");

public:
    static constexpr const char* name = "cubicSpline";
    static constexpr double supportFactor = 2.0; ///< support radius / h

    explicit CubicSpline(double h)
        : KernelBase<CubicSpline<Dim>>(h, Dim == 2 ? 10.0 / (7.0 * std::numbers::pi * h * h)
                                                   : 1.0 / (std::numbers::pi * h * h * h)) {}

    /// W(r) [m^-d]
    double W(double r) const {
        const double q = r * invH_;
        if (q < 1.0) {
            return alpha_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
        }
        if (q < 2.0) {
            const double t = 2.0 - q;
            return alpha_ * 0.25 * t * t * t;
        }
        return 0.0;
    }

    /// F(r) = (1/r) dW/dr, so that grad_a W_ab = F(r_ab) r_ab; finite at r = 0 [m^-(d+2)]
    double F(double r) const {
        const double q = r * invH_;
        const double c = alpha_ * invH_ * invH_;
        if (q < 1.0) {
            return c * (-3.0 + 2.25 * q);
        }
        if (q < 2.0) {
            const double t = 2.0 - q;
            return -c * 0.75 * t * t / q;
        }
        return 0.0;
    }

private:
    using KernelBase<CubicSpline<Dim>>::alpha_;
    using KernelBase<CubicSpline<Dim>>::invH_;
};

} // namespace sluice::kernels
