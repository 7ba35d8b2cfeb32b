// SPDX-License-Identifier: Apache-2.0
#pragma once
// Quintic B-spline kernel (Morris 1996; Morris, Fox & Zhu 1997), support 3h. doc/theory.md §2.3.
//
//   W(q) = alpha_d * { (3-q)^5 - 6(2-q)^5 + 15(1-q)^5   0 <= q < 1
//                    { (3-q)^5 - 6(2-q)^5               1 <= q < 2
//                    { (3-q)^5                          2 <= q < 3
//                    { 0                                q >= 3,     q = r / h
//   alpha_2 = 7 / (478 pi h^2),  alpha_3 = 1 / (120 pi h^3)                     [m^-d]
//   (3 / (359 pi h^3), quoted in some texts, does not normalise: doc/theory.md §2.3.)
//
// Example specification (system/sphDict):
//   kernel:
//     type: quinticSpline
//     smoothingLengthRatio: 1.0   # h / dx; the support is 3h
//
// Reference: J.P. Morris, P.J. Fox, Y. Zhu (1997), Modeling low Reynolds number incompressible
// flows using SPH, J. Comput. Phys. 136:214-226.

#include "kernels/KernelBase.hpp"

#include <cmath>
#include <numbers>

namespace sluice::kernels {

template <int Dim>
class QuinticSpline : public KernelBase<QuinticSpline<Dim>> {
    static_assert(Dim == 2 || Dim == 3, "kernels are defined in 2D and 3D");

public:
    static constexpr const char* name = "quinticSpline";
    static constexpr double supportFactor = 3.0; ///< support radius / h

    explicit QuinticSpline(double h)
        : KernelBase<QuinticSpline<Dim>>(h, Dim == 2
                                                ? 7.0 / (478.0 * std::numbers::pi * h * h)
                                                : 1.0 / (120.0 * std::numbers::pi * h * h * h)) {}

    /// W(r) [m^-d]
    double W(double r) const {
        // Each piece is 0 beyond its knot (max(0, k - q)), so no branch is needed; subtracting or
        // adding that 0 leaves the sum's bits as they were.
        const double q = r * invH_;
        double w = pow5(positivePart(3.0 - q));
        w -= 6.0 * pow5(positivePart(2.0 - q));
        w += 15.0 * pow5(positivePart(1.0 - q));
        return alpha_ * w;
    }

    /// F(r) = (1/r) dW/dr, so that grad_a W_ab = F(r_ab) r_ab; finite at r = 0 [m^-(d+2)]
    double F(double r) const {
        const double q = r * invH_;
        const double c = alpha_ * invH_ * invH_;
        double dWdq = pow4(positivePart(3.0 - q));
        dWdq -= 6.0 * pow4(positivePart(2.0 - q));
        dWdq += 15.0 * pow4(positivePart(1.0 - q));
        const double f = -5.0 * c * dWdq / (q > 0.0 ? q : 1.0);
        return q > 0.0 ? f : -120.0 * c; // at q = 0 the limit of dW/dq / q: d^2W/dq^2
    }

private:
    static double pow4(double x) {
        const double x2 = x * x;
        return x2 * x2;
    }
    static double pow5(double x) { return pow4(x) * x; }

    using KernelBase<QuinticSpline<Dim>>::alpha_;
    using KernelBase<QuinticSpline<Dim>>::invH_;
};

} // namespace sluice::kernels
