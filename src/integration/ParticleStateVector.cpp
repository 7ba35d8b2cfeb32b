// SPDX-License-Identifier: Apache-2.0
// The vector operations of ParticleStateVector. Every operation treats the state as one list
// of doubles: the positions, then the velocities, then the densities.

#include "ParticleStateVector.hpp"

#include "core/Parallel.hpp"

#include <sundials/sundials_nvector.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sluice::integration {

namespace {

/// The three arrays of a state as (pointer, length) blocks.
template <int Dim>
struct Blocks {
    double* data[3];
    std::ptrdiff_t size[3];
    explicit Blocks(ParticleState<Dim>& s)
        : data{s.position.empty() ? nullptr : s.position.data()->data(),
               s.velocity.empty() ? nullptr : s.velocity.data()->data(), s.density.data()}
        , size{static_cast<std::ptrdiff_t>(Dim * s.position.size()),
               static_cast<std::ptrdiff_t>(Dim * s.velocity.size()),
               static_cast<std::ptrdiff_t>(s.density.size())} {}
};

template <int Dim>
ParticleState<Dim>& state(N_Vector v) {
    return *static_cast<ParticleState<Dim>*>(v->content);
}

/// f(z[i], x[i], y[i]) over every double of the three vectors (x, y may be z).
template <int Dim, class F>
void forEach(N_Vector z, N_Vector x, N_Vector y, F&& f) {
    Blocks<Dim> bz(state<Dim>(z)), bx(state<Dim>(x)), by(state<Dim>(y));
    for (int b = 0; b < 3; ++b) {
        double* zd = bz.data[b];
        const double* xd = bx.data[b];
        const double* yd = by.data[b];
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < bz.size[b]; ++i) {
            f(zd[i], xd[i], yd[i]);
        }
    }
}

/// How many of a state's particles its reductions count: all, or a parallel run's owned ones.
template <int Dim>
std::ptrdiff_t counted(const ParticleState<Dim>& s) {
    const std::size_t n = s.density.size();
    return static_cast<std::ptrdiff_t>(s.ranks ? std::min(s.ranks->owned(), n) : n);
}

/// The sum of g(x[i], y[i]) over every counted double, in a fixed order (core/Parallel.hpp:
/// ARKODE's error norms decide the steps, which a restart must take again), then over the ranks.
template <int Dim, class G>
double sum(N_Vector x, N_Vector y, G&& g) {
    const auto& s = state<Dim>(x);
    Blocks<Dim> bx(state<Dim>(x)), by(state<Dim>(y));
    const std::ptrdiff_t n = counted(s);
    const std::ptrdiff_t size[3] = {Dim * n, Dim * n, n};
    double total = 0.0;
    for (int b = 0; b < 3; ++b) {
        const double* xd = bx.data[b];
        const double* yd = by.data[b];
        total += core::orderedSum(size[b], [&](std::ptrdiff_t i) { return g(xd[i], yd[i]); });
    }
    return s.ranks ? s.ranks->sum(total) : total;
}

template <int Dim, class G>
double maximum(N_Vector x, G&& g) {
    const auto& s = state<Dim>(x);
    Blocks<Dim> bx(state<Dim>(x));
    const std::ptrdiff_t n = counted(s);
    const std::ptrdiff_t size[3] = {Dim * n, Dim * n, n};
    double m = -std::numeric_limits<double>::infinity();
    for (int b = 0; b < 3; ++b) {
        const double* xd = bx.data[b];
#pragma omp parallel for schedule(static) reduction(max : m)
        for (std::ptrdiff_t i = 0; i < size[b]; ++i) {
            m = std::max(m, g(xd[i]));
        }
    }
    return s.ranks ? s.ranks->max(m) : m;
}

template <int Dim>
sunindextype length(N_Vector v) {
    const auto& s = state<Dim>(v);
    return static_cast<sunindextype>(Dim * (s.position.size() + s.velocity.size()) +
                                     s.density.size());
}

/// The number of doubles the reductions count, over every rank.
template <int Dim>
double countedLength(N_Vector v) {
    const auto& s = state<Dim>(v);
    const auto n = static_cast<double>((2 * Dim + 1) * counted(s));
    return s.ranks ? s.ranks->sum(n) : n;
}

template <int Dim>
void setOps(N_Vector v);

template <int Dim>
N_Vector cloneEmpty(N_Vector w) {
    N_Vector v = N_VNewEmpty(w->sunctx);
    if (!v || N_VCopyOps(w, v) != 0) {
        return nullptr;
    }
    v->content = nullptr;
    return v;
}

template <int Dim>
N_Vector clone(N_Vector w) {
    N_Vector v = cloneEmpty<Dim>(w);
    if (!v) {
        return nullptr;
    }
    const auto& s = state<Dim>(w);
    auto* c = new ParticleState<Dim>;
    c->position.resize(s.position.size());
    c->velocity.resize(s.velocity.size());
    c->density.resize(s.density.size());
    c->ranks = s.ranks;
    v->content = c;
    return v;
}

template <int Dim>
void destroy(N_Vector v) {
    if (!v) {
        return;
    }
    delete static_cast<ParticleState<Dim>*>(v->content);
    v->content = nullptr;
    N_VFreeEmpty(v);
}

template <int Dim>
void setOps(N_Vector v) {
    auto* o = v->ops;
    o->nvgetvectorid = [](N_Vector) { return SUNDIALS_NVEC_CUSTOM; };
    o->nvclone = clone<Dim>;
    o->nvcloneempty = cloneEmpty<Dim>;
    o->nvdestroy = destroy<Dim>;
    o->nvgetlength = length<Dim>;
    o->nvspace = [](N_Vector x, sunindextype* lrw, sunindextype* liw) {
        *lrw = length<Dim>(x);
        *liw = 0;
    };
    o->nvlinearsum = [](double a, N_Vector x, double b, N_Vector y, N_Vector z) {
        forEach<Dim>(z, x, y, [a, b](double& zi, double xi, double yi) { zi = a * xi + b * yi; });
    };
    o->nvconst = [](double c, N_Vector z) {
        forEach<Dim>(z, z, z, [c](double& zi, double, double) { zi = c; });
    };
    o->nvprod = [](N_Vector x, N_Vector y, N_Vector z) {
        forEach<Dim>(z, x, y, [](double& zi, double xi, double yi) { zi = xi * yi; });
    };
    o->nvdiv = [](N_Vector x, N_Vector y, N_Vector z) {
        forEach<Dim>(z, x, y, [](double& zi, double xi, double yi) { zi = xi / yi; });
    };
    o->nvscale = [](double c, N_Vector x, N_Vector z) {
        forEach<Dim>(z, x, x, [c](double& zi, double xi, double) { zi = c * xi; });
    };
    o->nvabs = [](N_Vector x, N_Vector z) {
        forEach<Dim>(z, x, x, [](double& zi, double xi, double) { zi = std::abs(xi); });
    };
    o->nvinv = [](N_Vector x, N_Vector z) {
        forEach<Dim>(z, x, x, [](double& zi, double xi, double) { zi = 1.0 / xi; });
    };
    o->nvaddconst = [](N_Vector x, double b, N_Vector z) {
        forEach<Dim>(z, x, x, [b](double& zi, double xi, double) { zi = xi + b; });
    };
    o->nvcompare = [](double c, N_Vector x, N_Vector z) {
        forEach<Dim>(z, x, x,
                     [c](double& zi, double xi, double) { zi = std::abs(xi) >= c ? 1.0 : 0.0; });
    };
    o->nvdotprod = [](N_Vector x, N_Vector y) {
        return sum<Dim>(x, y, [](double xi, double yi) { return xi * yi; });
    };
    o->nvmaxnorm = [](N_Vector x) {
        return std::max(0.0, maximum<Dim>(x, [](double xi) { return std::abs(xi); }));
    };
    o->nvmin = [](N_Vector x) { return -maximum<Dim>(x, [](double xi) { return -xi; }); };
    o->nvl1norm = [](N_Vector x) {
        return sum<Dim>(x, x, [](double xi, double) { return std::abs(xi); });
    };
    o->nvwrmsnorm = [](N_Vector x, N_Vector w) {
        const double s = sum<Dim>(x, w, [](double xi, double wi) { return xi * wi * xi * wi; });
        return std::sqrt(s / countedLength<Dim>(x));
    };
}

} // namespace

template <int Dim>
N_Vector newParticleStateVector(std::size_t n, SUNContext context, const RankReductions* ranks) {
    N_Vector v = N_VNewEmpty(context);
    if (!v) {
        throw std::runtime_error("SUNDIALS: N_VNewEmpty failed");
    }
    setOps<Dim>(v);
    auto* c = new ParticleState<Dim>;
    c->position.assign(n, ParticleState<Dim>::Vec::Zero());
    c->velocity.assign(n, ParticleState<Dim>::Vec::Zero());
    c->density.assign(n, 0.0);
    c->ranks = ranks;
    v->content = c;
    return v;
}

template <int Dim>
ParticleState<Dim>& particleState(N_Vector v) {
    return state<Dim>(v);
}

template N_Vector newParticleStateVector<2>(std::size_t, SUNContext, const RankReductions*);
template N_Vector newParticleStateVector<3>(std::size_t, SUNContext, const RankReductions*);
template ParticleState<2>& particleState<2>(N_Vector);
template ParticleState<3>& particleState<3>(N_Vector);

} // namespace sluice::integration
