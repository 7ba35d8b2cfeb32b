// SPDX-License-Identifier: Apache-2.0
#pragma once
// latticeInstability: the linear stability of WCSPH particles at rest on the square (2D) or
// cubic (3D) lattice of spacing dx under a uniform absolute pressure P (doc/theory.md §5.5).
//
// Displace every particle by a small u e^(i k.x). The symmetric pressure gradient (Eq. 3-13)
// and the continuity equation (Eq. 3-10) with the Tait equation of state (dP/drho = c0^2) give
// d^2u/dt^2 = -Omega(k) u with
//
//   Omega(k) = s [ c0^2 G G^T + (2 P / rho) T ],
//   G(k) = dx^d sum_b grad W(r_b) sin(k . r_b),
//   T(k) = dx^d sum_b grad grad W(r_b) (1 - cos(k . r_b)),
//   grad grad W(r) = F(r) I + F'(r) / r r r^T,   F = (dW/dr) / r,
//
// over the lattice points r_b, s the pressure gradient's lattice scale (1 without the lattice
// correction). The first term is sound: it stiffens compressions. The second is the pressure's
// own stiffness: in the continuum it is k k^T and gives a transverse wave nothing, so on the
// lattice its sign for transverse waves is a property of the kernel and h/dx. Where an
// eigenvalue -lambda of Omega is negative, that mode grows as e^(sqrt(lambda) t); the rate
// scales as sqrt(P / rho) / dx. G vanishes at the edge of the Brillouin zone (k dx = pi), so
// sound cannot stabilise those modes. Wendland C2 at h/dx 1.3 has such a mode (2D: 50 /s at
// P = 4 kPa, dx = 1 cm) and a tank at rest with it does not stay at rest; at h/dx 1.4 the rate
// is 4 /s in 2D and 0 in 3D, with the same neighbours (validation test LatticeStability).
//
// k is sampled on a grid of [0, pi/dx]^d (the lattice's symmetry covers the rest).
//
// latticeJacobiSpectralRadius (below) applies the same Fourier analysis to IISPH's pressure
// system: the relaxation its Jacobi sweep can take on the lattice.

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace sluice::kernels {

/// The points r_b of the square (2D) or cubic (3D) lattice of spacing dx with 0 < |r_b| < radius.
template <int Dim>
std::vector<Eigen::Matrix<double, Dim, 1>> latticePoints(double radius, double dx) {
    std::vector<Eigen::Matrix<double, Dim, 1>> points;
    const int reach = static_cast<int>(std::ceil(radius / dx));
    Eigen::Array<int, Dim, 1> index = Eigen::Array<int, Dim, 1>::Constant(-reach);
    while (true) {
        const Eigen::Matrix<double, Dim, 1> x = index.template cast<double>().matrix() * dx;
        if (x.norm() > 0.0 && x.norm() < radius) {
            points.push_back(x);
        }
        int axis = 0;
        while (axis < Dim && ++index(axis) > reach) {
            index(axis++) = -reach;
        }
        if (axis == Dim) {
            return points;
        }
    }
}

/// Calls visit(k) for the wavevectors k of a grid of [0, pi/dx]^d with `samples` values per axis
/// (the zone edge included) except k = 0; the lattice's symmetry covers the rest of the zone.
template <int Dim, class Visit>
void forEachWavevector(double dx, int samples, Visit&& visit) {
    const double step = M_PI / dx / (samples - 1);
    Eigen::Array<int, Dim, 1> sample = Eigen::Array<int, Dim, 1>::Zero();
    while (true) {
        const Eigen::Matrix<double, Dim, 1> k = sample.template cast<double>().matrix() * step;
        if (k.squaredNorm() > 0.0) {
            visit(k);
        }
        int axis = 0;
        while (axis < Dim && ++sample(axis) >= samples) {
            sample(axis++) = 0;
        }
        if (axis == Dim) {
            return;
        }
    }
}

template <int Dim>
struct LatticeMode {
    double growthRate = 0.0; ///< [1/s]; 0: stable
    Eigen::Matrix<double, Dim, 1> wavevector = Eigen::Matrix<double, Dim, 1>::Zero(); ///< [1/m]
};

/// The fastest-growing lattice mode (growthRate 0 when every sampled mode is stable).
/// @param pressure absolute pressure P [Pa]; @param density rho [kg/m^3]; @param soundSpeed c0
/// [m/s]; @param gradientScale s; @param samples k values per axis (the zone edge included)
template <int Dim, class Kernel>
LatticeMode<Dim> latticeInstability(const Kernel& W, double dx, double pressure, double density,
                                    double soundSpeed, double gradientScale = 1.0,
                                    int samples = Dim == 2 ? 64 : 20) {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    using Mat = Eigen::Matrix<double, Dim, Dim>;
    // The lattice points inside the support, with grad W and grad grad W there.
    const std::vector<Vec> r = latticePoints<Dim>(W.supportRadius(), dx);
    std::vector<Vec> gradW;
    std::vector<Mat> hessian;
    const double eps = 1e-6 * W.supportRadius();
    for (const Vec& x : r) {
        const double d = x.norm();
        const double F = W.F(d);
        const double dF = (W.F(d + eps) - W.F(d - eps)) / (2.0 * eps);
        gradW.push_back(F * x);
        hessian.push_back(F * Mat::Identity() + (dF / d) * x * x.transpose());
    }
    const double volume = std::pow(dx, Dim);
    LatticeMode<Dim> worst;
    double worstLambda = 0.0;
    forEachWavevector<Dim>(dx, samples, [&](const Vec& k) {
        Vec G = Vec::Zero();
        Mat T = Mat::Zero();
        for (std::size_t b = 0; b < r.size(); ++b) {
            const double phase = k.dot(r[b]);
            G += std::sin(phase) * gradW[b];
            T += (1.0 - std::cos(phase)) * hessian[b];
        }
        G *= volume;
        T *= volume;
        const Mat omega = gradientScale * (soundSpeed * soundSpeed * G * G.transpose() +
                                           (2.0 * pressure / density) * T);
        const double lambda =
            Eigen::SelfAdjointEigenSolver<Mat>(omega, Eigen::EigenvaluesOnly).eigenvalues()(0);
        // An eigenvalue within round-off of zero (sound alone, c0^2 G G^T, has a zero one
        // in every direction normal to G) is not a growing mode.
        const double roundOff = 1e-10 * omega.norm();
        if (lambda < -roundOff && lambda < worstLambda) {
            worstLambda = lambda;
            worst.wavevector = k;
        }
    });
    worst.growthRate = worstLambda < 0.0 ? std::sqrt(-worstLambda) : 0.0;
    return worst;
}

/// The largest eigenvalue mu_max of D^-1 A for IISPH's pressure system (doc/theory.md §10.3,
/// Eqs. 10.6 and 10.7) on the lattice, at rest density and with gradientScale s on the pressure
/// acceleration. A pressure wave p_b = e^(i k.x_b) gives a^p = -(s m / rho0^2) i G(k) with
/// G(k) = sum_b sin(k . r_b) grad W(r_b), so (A p)_i = -(dt^2 m^2 s / (sigma rho0^2)) |G|^2 p_i,
/// while a_ii = -(dt^2 m^2 / (sigma rho0^2)) sum_b |grad W(r_b)|^2 (d_ii = 0 on the lattice):
///
///   mu(k) = s |G(k)|^2 / sum_b |grad W(r_b)|^2.
///
/// The relaxed Jacobi sweep multiplies the mode by 1 - omega mu(k), so it converges for
/// omega < 2 / mu_max. Wendland C2 at h/dx 1.39: mu_max = 2.9 in 2D and 5.0 in 3D; at 1.3
/// 2.6 and 4.2; 2D at 1.7: 4.2.
template <int Dim, class Kernel>
double latticeJacobiSpectralRadius(const Kernel& W, double dx, double gradientScale = 1.0,
                                   int samples = Dim == 2 ? 64 : 25) {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    const std::vector<Vec> points = latticePoints<Dim>(W.supportRadius(), dx);
    std::vector<Vec> gradW;
    double squares = 0.0;
    for (const Vec& x : points) {
        gradW.push_back(W.F(x.norm()) * x);
        squares += gradW.back().squaredNorm();
    }
    double largest = 0.0;
    forEachWavevector<Dim>(dx, samples, [&](const Vec& k) {
        Vec G = Vec::Zero();
        for (std::size_t b = 0; b < points.size(); ++b) {
            G += std::sin(k.dot(points[b])) * gradW[b];
        }
        largest = std::max(largest, G.squaredNorm());
    });
    return gradientScale * largest / squares;
}

} // namespace sluice::kernels
