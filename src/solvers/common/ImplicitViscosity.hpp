// SPDX-License-Identifier: Apache-2.0
#pragma once
// ImplicitViscosity: the implicit viscous step of seed Eq. 3-22 (doc/theory.md §6.5),
// taken after the pressure has updated the velocity (Rocky's order):
//
//   (I - dt L) v^{n+1} = v*
//
// L is the operator of the chosen model, Morris (3-19) or Cleary (3-20), both linear in v:
//
//   (L v)_a = sum_b apply(c_ab, r_ab, v_a - v_b) + sum_w apply(c_aw, r_aw, v_a - v_w)
//
// b fluid neighbours, w wall neighbours, c_ab the model's pair coefficient (coefficient(),
// evaluated once per solve). The walls' no-slip velocity v_w enters in one of two ways:
//
// - WallVelocity::fixed: as given (the dynamic boundary's own wall velocity), constant during
//   the solve, so it moves to the right-hand side. Multiplied by the particle masses the system
//   is then symmetric positive definite (m_a c_ab = m_b c_ba and c_ab <= 0), and SUNDIALS'
//   preconditioned conjugate gradient (SUNLinSol_PCG) solves it.
// - WallVelocity::mirrored: Adami et al.'s mirror through the fluid,
//   v_w = 2 u_w - sum_f W_wf v_f / sum_f W_wf (u_w the wall's own velocity), inside the
//   operator, so that v_w is that of v^{n+1}. Lagged by a step instead, the mirror made the
//   error of a Poiseuille flow at nu dt / h^2 = 440 change sign every step and decay by only
//   2 % a step. The operator is then not symmetric, and SUNLinSol_SPGMR (restarted GMRES)
//   solves it.
//
// Both are matrix-free with the d x d block-Jacobi preconditioner
//
//   D_a = m_a (I - dt sum_b block(c_ab, r_ab)),
//
// warm-started from v* + dt a^v, a^v the viscous acceleration of the previous step (doc/theory.md
// §6.5, with the change scaled to this step's dt). A solve
// stops when ||(I - dt L) v - rhs||_2 <= tolerance ||rhs||_2 over the fluid (SUNDIALS' residual
// scaled by 1/m) or after maxIterations. Wall rows are the identity: walls keep their velocity.
//
// Example specification (system/sphDict):
//   viscosity:
//     model: morris            # or cleary
//     solution: implicit
//     implicit: {tolerance: 1.0e-6, maxIterations: 200}

#include "core/Strings.hpp"
#include "io/ParticleFile.hpp"
#include "io/SphDict.hpp"
#include "models/viscosity/ViscosityModels.hpp"
#include "particles/NeighbourSearch.hpp"
#include "particles/ParticleSet.hpp"

#include <Eigen/Dense>

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

// SUNDIALS' opaque types, so that this header does not pull in its C headers.
struct _generic_N_Vector;
struct _generic_SUNLinearSolver;
struct _SUNContext;

namespace sluice::solvers {

template <int Dim>
class ImplicitViscosity {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;
    using Mat = Eigen::Matrix<double, Dim, Dim>;

    struct Settings {
        double tolerance = 1.0e-6; ///< relative residual
        int maxIterations = 200;
    };
    /// How the walls' velocity enters the operator (see the header comment).
    enum class WallVelocity { fixed, mirrored };
    struct Result {
        int iterations = 0;
        double residual = 0.0; ///< ||(I - dt L) v - rhs|| / ||rhs||
        bool converged = true;
    };

    explicit ImplicitViscosity(Settings settings);
    /// The solve viscosity.solution: implicit asks for (nothing for explicit or model none),
    /// with the warm start of a restart's start file.
    static std::unique_ptr<ImplicitViscosity> fromDict(const io::SphDict& sph,
                                                       const io::Extras& start, bool restarted,
                                                       std::size_t particles) {
        if (sph.viscosity.solution != "implicit" || sph.viscosity.model == "none") {
            return nullptr;
        }
        auto v = std::make_unique<ImplicitViscosity>(
            Settings{sph.viscosity.implicitTolerance, sph.viscosity.implicitMaxIterations});
        if (restarted) {
            v->restoreFrom(start, particles);
        }
        return v;
    }
    ~ImplicitViscosity();
    ImplicitViscosity(const ImplicitViscosity&) = delete;
    ImplicitViscosity& operator=(const ImplicitViscosity&) = delete;

    /// One implicit viscous step of size dt: the fluid's set.velocity goes from v* to v^{n+1}.
    /// wallVelocity: with WallVelocity::fixed the velocity the viscous terms see of each wall
    /// particle; with mirrored it is not read (the walls' own set.velocity is mirrored).
    template <class Kernel, class Viscosity>
    Result solve(particles::ParticleSet<Dim>& set, const particles::NeighbourSearch<Dim>& search,
                 const Kernel& W, const Viscosity& model, WallVelocity walls,
                 const std::vector<Vec>& wallVelocity, double dt);

    /// Keeps the warm start with its particles after set.reorder(order).
    template <class Index>
    void reorder(const std::vector<Index>& order, particles::GatherBuffer& buffer) {
        if (change_.size() == order.size()) {
            buffer.apply(change_, order);
        }
    }
    /// Keeps the warm start of the particles kept by set.keep(kept).
    void keep(const std::vector<std::size_t>& kept, particles::GatherBuffer& buffer) {
        if (!change_.empty()) {
            buffer.apply(change_, kept);
        }
    }
    /// The viscous acceleration (v^{n+1} - v*) / dt of the last step, per particle (the warm
    /// start), for a restart that continues bit for bit.
    const std::vector<Vec>& lastChange() const { return change_; }
    /// The same as the time directory's array viscousAcceleration, and back.
    static io::ExtraArray toExtraArray(const std::vector<Vec>& change) {
        io::ExtraArray a{"viscousAcceleration", 3, std::vector<double>(3 * change.size(), 0.0)};
        for (std::size_t i = 0; i < change.size(); ++i) {
            for (int k = 0; k < Dim; ++k) {
                a.values[3 * i + static_cast<std::size_t>(k)] = change[i][k];
            }
        }
        return a;
    }
    /// Takes the warm start from a start file's viscousAcceleration, when it has one.
    void restoreFrom(const io::Extras& extras, std::size_t n) {
        const auto* a = extras.array("viscousAcceleration");
        if (!a || a->components != 3 || a->values.size() != 3 * n) {
            return;
        }
        change_.assign(n, Vec::Zero());
        for (std::size_t i = 0; i < n; ++i) {
            for (int k = 0; k < Dim; ++k) {
                change_[i][k] = a->values[3 * i + static_cast<std::size_t>(k)];
            }
        }
    }

private:
    /// PCG (fixed walls) or SPGMR (mirrored) on the mass-weighted system; set.velocity holds
    /// the guess and gets the solution.
    Result runKrylov(particles::ParticleSet<Dim>& set, WallVelocity walls);
    static int applyOperator(void* self, _generic_N_Vector* v, _generic_N_Vector* z);
    static int applyPreconditioner(void* self, _generic_N_Vector* r, _generic_N_Vector* z,
                                   double tol, int type);
    void ensureSize(std::size_t n);

    Settings settings_;
    _SUNContext* context_ = nullptr;
    _generic_SUNLinearSolver* pcg_ = nullptr;
    _generic_SUNLinearSolver* gmres_ = nullptr;
    _generic_N_Vector* x_ = nullptr;     ///< wraps set.velocity
    _generic_N_Vector* b_ = nullptr;     ///< wraps rhs_
    _generic_N_Vector* scale_ = nullptr; ///< wraps inverseMass_
    std::size_t size_ = 0;

    std::vector<std::size_t> start_; ///< n + 1 offsets into entry_
    std::vector<double> entry_;      ///< fluid rows: c_ab; wall rows (mirrored): W_wf / sum W
    std::vector<Vec> wallLinear_;    ///< mirrored: -sum_f W_wf v_f / sum W of the iterate
    std::vector<Mat> inverseBlock_;  ///< D_a^{-1} (with the mass)
    std::vector<Vec> rhs_;           ///< m_a (v*_a - dt sum_w apply(c_aw, r_aw, v_w))
    std::vector<Vec> inverseMass_;   ///< 1 / m_a in every component: PCG's scaling
    std::vector<Vec> change_;        ///< (v^{n+1} - v*) / dt of the last step [m/s^2]
    std::vector<Vec> scratch_;
    std::function<void(const Vec*, Vec*)> operator_; ///< z = M (I - dt L) v, this solve's
};

template <int Dim>
template <class Kernel, class Viscosity>
typename ImplicitViscosity<Dim>::Result
ImplicitViscosity<Dim>::solve(particles::ParticleSet<Dim>& set,
                              const particles::NeighbourSearch<Dim>& search, const Kernel& W,
                              const Viscosity& model, WallVelocity walls,
                              const std::vector<Vec>& wallVelocity, double dt) {
    const std::size_t n = set.size();
    const bool mirrored = walls == WallVelocity::mirrored;
    ensureSize(n);
    if (change_.size() != n) {
        change_.assign(n, Vec::Zero());
    }
    wallLinear_.assign(n, Vec::Zero());
    // Offsets of the rows' entries: every fluid row, and the wall rows when mirrored.
    start_.resize(n + 1);
    start_[0] = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const bool listed = mirrored || set.kindOf(i) == particles::Kind::fluid;
        start_[i + 1] = start_[i] + (listed ? search.neighbours(i).size() : 0);
    }
    entry_.resize(start_[n]);
    const auto m = static_cast<std::ptrdiff_t>(n);
    const auto isFluid = [&](std::size_t i) { return set.kindOf(i) == particles::Kind::fluid; };
    // The walls' mirror weights W_wf / sum_f W_wf.
    if (mirrored) {
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t w = 0; w < m; ++w) {
            if (isFluid(w)) {
                continue;
            }
            const auto list = search.neighbours(w);
            double sum = 0.0;
            for (std::size_t j = 0; j < list.size(); ++j) {
                const double Wwf =
                    W.W(search.separation(set.position[w], set.position[list[j]]).norm());
                entry_[start_[w] + j] = Wwf;
                sum += Wwf;
            }
            for (std::size_t j = 0; j < list.size() && sum > 0.0; ++j) {
                entry_[start_[w] + j] /= sum; // sum 0: the listed fluid is all in the skin
            }
        }
    }
    // The pair coefficients, the right-hand side, the preconditioner blocks and the warm start.
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t a = 0; a < m; ++a) {
        const double ma = set.mass[a];
        inverseMass_[a] = Vec::Constant(1.0 / ma);
        if (!isFluid(a)) {
            rhs_[a] = ma * set.velocity[a];
            inverseBlock_[a] = Mat::Identity() / ma;
            continue;
        }
        const Vec xa = set.position[a];
        const double rhoa = set.density[a];
        Vec wallTerm = Vec::Zero();
        Mat block = Mat::Identity();
        std::size_t e = start_[a];
        for (const auto b : search.neighbours(a)) {
            const Vec rab = search.separation(xa, set.position[b]);
            const double r2 = rab.squaredNorm();
            const double c =
                model.coefficient(set.mass[b], rhoa, set.density[b], r2, W.F(std::sqrt(r2)));
            entry_[e++] = c;
            block -= dt * Viscosity::template block<Mat>(c, rab);
            if (!isFluid(b)) {
                // The constant part of the wall's velocity: 2 u_w mirrored, or all of it.
                const Vec constant = mirrored ? Vec(2.0 * set.velocity[b]) : wallVelocity[b];
                wallTerm += Viscosity::apply(c, rab, constant);
            }
        }
        rhs_[a] = ma * (set.velocity[a] - dt * wallTerm);
        inverseBlock_[a] = block.inverse() / ma;
        set.velocity[a] += dt * change_[a]; // warm start
    }
    operator_ = [&, dt, mirrored](const Vec* v, Vec* z) {
        if (mirrored) {
            // The part of the walls' no-slip velocity that the fluid's v sets.
#pragma omp parallel for schedule(static)
            for (std::ptrdiff_t w = 0; w < m; ++w) {
                if (isFluid(w)) {
                    continue;
                }
                Vec sum = Vec::Zero();
                std::size_t e = start_[w];
                for (const auto f : search.neighbours(w)) {
                    sum += entry_[e++] * v[f];
                }
                wallLinear_[w] = -sum;
            }
        }
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t a = 0; a < m; ++a) {
            const double ma = set.mass[a];
            if (!isFluid(a)) {
                z[a] = ma * v[a];
                continue;
            }
            const Vec xa = set.position[a];
            const Vec va = v[a];
            Vec Lv = Vec::Zero();
            std::size_t e = start_[a];
            for (const auto b : search.neighbours(a)) {
                const Vec rab = search.separation(xa, set.position[b]);
                const Vec vab = isFluid(b) ? Vec(va - v[b]) : Vec(va - wallLinear_[b]);
                Lv += Viscosity::apply(entry_[e++], rab, vab);
            }
            z[a] = ma * (va - dt * Lv);
        }
    };
    // v* (the warm start taken off again), to form the change.
    scratch_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t a = 0; a < m; ++a) {
        scratch_[a] = set.velocity[a] - dt * change_[a];
    }
    const Result result = runKrylov(set, walls);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t a = 0; a < m; ++a) {
        change_[a] = isFluid(a) ? Vec((set.velocity[a] - scratch_[a]) / dt) : Vec::Zero();
    }
    return result;
}

/// A warning in the step's report when the implicit viscous solve stopped unconverged.
template <class Result, class Report>
void addViscousSolveWarning(const Result& solve, Report& report) {
    if (!solve.converged) {
        report.warnings.push_back(
            {"viscous solve not converged",
             "the implicit viscous solve stopped after " + std::to_string(solve.iterations) +
                 " iterations (viscosity.implicit.maxIterations) at relative residual " +
                 core::formatNumber(solve.residual)});
    }
}

/// The implicit viscous step with the case's model. A model that is not linear never comes
/// here: models::createViscosity refuses solution: implicit with it.
template <int Dim, class Kernel>
typename ImplicitViscosity<Dim>::Result
solveImplicitly(ImplicitViscosity<Dim>& implicit, const models::ViscosityModel& model,
                particles::ParticleSet<Dim>& set, const particles::NeighbourSearch<Dim>& search,
                const Kernel& W, typename ImplicitViscosity<Dim>::WallVelocity walls,
                const std::vector<Eigen::Matrix<double, Dim, 1>>& wallVelocity, double dt) {
    return models::withViscosity(
        model, [&](const auto& viscosity) -> typename ImplicitViscosity<Dim>::Result {
            using Model = std::decay_t<decltype(viscosity)>;
            if constexpr (Model::linear) {
                return implicit.solve(set, search, W, viscosity, walls, wallVelocity, dt);
            } else {
                throw std::logic_error(std::string("viscosity model ") + Model::name +
                                       " cannot be solved implicitly");
            }
        });
}

} // namespace sluice::solvers
