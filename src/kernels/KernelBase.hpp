// SPDX-License-Identifier: Apache-2.0
#pragma once
// KernelBase<Kernel>: what every radial kernel shares, so that a kernel's file holds only its
// own W(r), F(r), support factor and normalisation: the smoothing length h, 1/h and the
// normalisation alpha_d, the support radius (Kernel::supportFactor h) and dW/dr = F(r) r.

#include <cmath>

namespace sluice::kernels {

/// max(0, x), exactly, with no branch: x + |x| is 2x or 0 without rounding, and halving it is
/// exact. (GCC compiles std::max(0.0, x) and x > 0 ? x : 0 to a compare and a jump, which the
/// pair loops mispredict wherever their q falls on either side of a knot at random.)
inline double positivePart(double x) {
    return 0.5 * (x + std::abs(x));
}

template <class Kernel>
class KernelBase {
public:
    double h() const { return h_; }                                     ///< smoothing length [m]
    double supportRadius() const { return Kernel::supportFactor * h_; } ///< [m]

    /// dW/dr [m^-(d+1)]
    double dWdr(double r) const { return static_cast<const Kernel&>(*this).F(r) * r; }

protected:
    /// @param h smoothing length [m]; @param alpha the normalisation alpha_d [m^-d]
    KernelBase(double h, double alpha)
        : h_(h)
        , invH_(1.0 / h)
        , alpha_(alpha) {}

    double h_;
    double invH_;
    double alpha_;
};

} // namespace sluice::kernels
