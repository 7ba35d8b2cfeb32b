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

#include <algorithm>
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

    /// W(r) [m^-d]. The end of the support needs no test (positivePart); both pieces are formed
    /// and one selected at q = 1, a select the compiler may still make a jump.
    double W(double r) const {
        const double q = r * invH_;
        const double t = positivePart(2.0 - q); // 0 from q = 2 on
        const double inner = alpha_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
        const double outer = alpha_ * 0.25 * t * t * t;
        return q < 1.0 ? inner : outer;
    }

    /// F(r) = (1/r) dW/dr, so that grad_a W_ab = F(r_ab) r_ab; finite at r = 0 [m^-(d+2)]
    /// (As W; the outer piece divides by max(q, 1), which is q wherever that piece is taken.)
    double F(double r) const {
        const double q = r * invH_;
        const double c = alpha_ * invH_ * invH_;
        const double t = positivePart(2.0 - q);
        const double inner = c * (-3.0 + 2.25 * q);
        const double outer = -c * 0.75 * t * t / std::max(q, 1.0);
        return q < 1.0 ? inner : outer;
    }

private:
    using KernelBase<CubicSpline<Dim>>::alpha_;
    using KernelBase<CubicSpline<Dim>>::invH_;
};

} // namespace sluice::kernels
