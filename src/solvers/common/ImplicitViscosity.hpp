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
// In a parallel run (runOnRanks) the unknowns are the owned particles' velocities, [0, owned),
// in SUNDIALS' MPI vector (nvector_mpiplusx over its OpenMP vector), with every dot product
// summed over the particles in a fixed order and then over the ranks in rank order. Each
// application of the operator first gives the ghosts their owners' entries of the iterate (and,
// with mirrored walls, of the walls' mirrored part), so that an owned row reads its neighbours
// across the rank boundary; the solution's ghosts are refreshed at the end.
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
#include <type_traits>
#include <vector>

// SUNDIALS' opaque types, so that this header does not pull in its C headers.
struct _generic_N_Vector;
struct _generic_SUNLinearSolver;
struct _SUNContext;

namespace sluice::parallel {
class Communicator;
}

namespace sluice::solvers {

template <int Dim>
class ParallelParticles;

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
    /// prepareRows, the rows in a pair loop of this class's own, then solveRows.
    template <class Kernel, class Viscosity>
    Result solve(particles::ParticleSet<Dim>& set, const particles::NeighbourSearch<Dim>& search,
                 const Kernel& W, const Viscosity& model, WallVelocity walls,
                 const std::vector<Vec>& wallVelocity, double dt);

    // A solver whose pair loop runs at the positions and densities of the solve forms the fluid
    // rows there instead (ImplicitRows below): prepareRows before that loop, beginRow, addPair
    // and finishRow in it, and solveRows after the velocity is v*. wallVelocity must live until
    // the rows are formed.

    /// The rows' offsets and, with mirrored walls, the walls' mirror weights W_wf / sum_f W_wf.
    template <class Kernel>
    void prepareRows(const particles::ParticleSet<Dim>& set,
                     const particles::NeighbourSearch<Dim>& search, const Kernel& W,
                     WallVelocity walls, const std::vector<Vec>& wallVelocity);

    /// A fluid row being formed: its entries c_ab, in list order, and its sums
    /// sum_b block(c_ab, r_ab) and sum_w apply(c_aw, r_aw, constant part of v_w).
    struct RowSums {
        Mat block = Mat::Zero();
        Vec wallTerm = Vec::Zero();
        double* entry = nullptr;
    };
    RowSums beginRow(std::size_t a) {
        return {Mat::Zero(), Vec::Zero(), entry_.data() + start_[a]};
    }
    /// Neighbour b's entry of fluid particle a's row (density rhoa), from r_ab, r_ab^2 and F(r_ab).
    template <class Viscosity>
    void addPair(RowSums& row, const Viscosity& model, const particles::ParticleSet<Dim>& set,
                 double rhoa, const Vec& rab, double r2, double F, std::size_t b) const {
        const double c = model.coefficient(set.mass[b], rhoa, set.density[b], r2, F);
        *row.entry++ = c;
        row.block += Viscosity::template block<Mat>(c, rab);
        if (set.kindOf(b) != particles::Kind::fluid) {
            // The constant part of the wall's velocity: 2 u_w mirrored, or all of it.
            const Vec constant = mirrored_ ? Vec(2.0 * set.velocity[b]) : (*wallVelocity_)[b];
            row.wallTerm += Viscosity::apply(c, rab, constant);
        }
    }
    /// Keeps row a's sums for solveRows (in inverseBlock_ and rhs_, which solveRows forms from
    /// them).
    void finishRow(const RowSums& row, std::size_t a) {
        inverseBlock_[a] = row.block;
        rhs_[a] = row.wallTerm;
    }
    /// The step of size dt with the rows formed: set.velocity holds v*.
    template <class Viscosity>
    Result solveRows(particles::ParticleSet<Dim>& set,
                     const particles::NeighbourSearch<Dim>& search, const Viscosity& model,
                     WallVelocity walls, double dt);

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
    /// The warm start of the set's n particles (zero where there was none), for a parallel
    /// run's particles to carry to their new ranks and to their ghosts.
    std::vector<Vec>& warmStart(std::size_t n) {
        if (change_.size() != n) {
            change_.assign(n, Vec::Zero());
        }
        return change_;
    }
    /// Solves over the ranks of a parallel run: the rows of its owned particles, the ghosts'
    /// entries from their owners (see the header comment).
    void runOnRanks(const ParallelParticles<Dim>* ranks) { ranks_ = ranks; }
    /// The first count particles' change as the time directory's array viscousAcceleration,
    /// and back.
    static io::ExtraArray toExtraArray(const std::vector<Vec>& change, std::size_t count) {
        io::ExtraArray a{"viscousAcceleration", 3, std::vector<double>(3 * count, 0.0)};
        for (std::size_t i = 0; i < count; ++i) {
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
    /// The rows of a set of n particles: all of them, or a parallel run's owned ones.
    std::size_t rowCount(std::size_t n) const;
    /// The ranks the vectors span, or null in a serial run.
    const parallel::Communicator* ranks() const;
    void ensureSize(std::size_t n, std::size_t rows);
    void destroyVectors();
    /// The iterate v over the rows with the ghosts' entries after them: v itself in a serial
    /// run, otherwise a copy with the ghosts refreshed.
    const Vec* withGhosts(const Vec* v, std::size_t n);
    /// The ghosts' entries of v become their owners' (nothing in a serial run).
    void refreshGhosts(std::vector<Vec>& v) const;

    Settings settings_;
    _SUNContext* context_ = nullptr;
    _generic_SUNLinearSolver* pcg_ = nullptr;
    _generic_SUNLinearSolver* gmres_ = nullptr;
    _generic_N_Vector* x_ = nullptr;          ///< wraps set.velocity
    _generic_N_Vector* b_ = nullptr;          ///< wraps rhs_
    _generic_N_Vector* scale_ = nullptr;      ///< wraps inverseMass_
    std::vector<_generic_N_Vector*> vectors_; ///< x_, b_, scale_
    std::vector<_generic_N_Vector*> local_;   ///< a parallel run's: the MPI vectors' local parts
    std::size_t size_ = 0;                    ///< the rows
    const ParallelParticles<Dim>* ranks_ = nullptr;
    std::vector<Vec> iterate_; ///< a parallel run's iterate with its ghosts (withGhosts)

    std::vector<std::size_t> start_; ///< n + 1 offsets into entry_
    std::vector<double> entry_;      ///< fluid rows: c_ab; wall rows (mirrored): W_wf / sum W
    std::vector<Vec> wallLinear_;    ///< mirrored: -sum_f W_wf v_f / sum W of the iterate
    std::vector<Mat> inverseBlock_;  ///< D_a^{-1} (with the mass)
    std::vector<Vec> rhs_;           ///< m_a (v*_a - dt sum_w apply(c_aw, r_aw, v_w))
    std::vector<Vec> inverseMass_;   ///< 1 / m_a in every component: PCG's scaling
    std::vector<Vec> change_;        ///< (v^{n+1} - v*) / dt of the last step [m/s^2]
    std::vector<Vec> scratch_;
    std::function<void(const Vec*, Vec*)> operator_; ///< z = M (I - dt L) v, this solve's
    bool mirrored_ = false;                          ///< the walls of prepareRows
    const std::vector<Vec>* wallVelocity_ = nullptr; ///< the fixed walls' velocity of prepareRows
};

template <int Dim>
template <class Kernel>
void ImplicitViscosity<Dim>::prepareRows(const particles::ParticleSet<Dim>& set,
                                         const particles::NeighbourSearch<Dim>& search,
                                         const Kernel& W, WallVelocity walls,
                                         const std::vector<Vec>& wallVelocity) {
    const std::size_t n = set.size();
    const std::size_t rows = rowCount(n);
    mirrored_ = walls == WallVelocity::mirrored;
    wallVelocity_ = &wallVelocity;
    ensureSize(n, rows);
    // Offsets of the rows' entries: every fluid row, and the wall rows when mirrored (a
    // parallel run's ghosts have none).
    start_.resize(n + 1);
    start_[0] = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const bool listed = i < rows && (mirrored_ || set.kindOf(i) == particles::Kind::fluid);
        start_[i + 1] = start_[i] + (listed ? search.neighbours(i).size() : 0);
    }
    entry_.resize(start_[n]);
    if (!mirrored_) {
        return;
    }
    // The walls' mirror weights W_wf / sum_f W_wf.
    const auto m = static_cast<std::ptrdiff_t>(rows);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t w = 0; w < m; ++w) {
        if (set.kindOf(w) == particles::Kind::fluid) {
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

template <int Dim>
template <class Kernel, class Viscosity>
typename ImplicitViscosity<Dim>::Result
ImplicitViscosity<Dim>::solve(particles::ParticleSet<Dim>& set,
                              const particles::NeighbourSearch<Dim>& search, const Kernel& W,
                              const Viscosity& model, WallVelocity walls,
                              const std::vector<Vec>& wallVelocity, double dt) {
    prepareRows(set, search, W, walls, wallVelocity);
    const auto m = static_cast<std::ptrdiff_t>(size_);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t a = 0; a < m; ++a) {
        if (set.kindOf(a) != particles::Kind::fluid) {
            continue;
        }
        const Vec xa = set.position[a];
        auto row = beginRow(static_cast<std::size_t>(a));
        for (const auto b : search.neighbours(a)) {
            const Vec rab = search.separation(xa, set.position[b]);
            const double r2 = rab.squaredNorm();
            addPair(row, model, set, set.density[a], rab, r2, W.F(std::sqrt(r2)),
                    static_cast<std::size_t>(b));
        }
        finishRow(row, static_cast<std::size_t>(a));
    }
    return solveRows(set, search, model, walls, dt);
}

template <int Dim>
template <class Viscosity>
typename ImplicitViscosity<Dim>::Result
ImplicitViscosity<Dim>::solveRows(particles::ParticleSet<Dim>& set,
                                  const particles::NeighbourSearch<Dim>& search,
                                  const Viscosity& /*model*/, WallVelocity walls, double dt) {
    const std::size_t n = set.size();
    const bool mirrored = walls == WallVelocity::mirrored;
    if (change_.size() != n) {
        change_.assign(n, Vec::Zero());
    }
    wallLinear_.assign(n, Vec::Zero());
    scratch_.resize(n);
    const auto m = static_cast<std::ptrdiff_t>(size_); // the rows: prepareRows set them
    const auto isFluid = [&](std::size_t i) { return set.kindOf(i) == particles::Kind::fluid; };
    // The right-hand side, the preconditioner blocks, v* (to form the change) and the warm start.
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t a = 0; a < m; ++a) {
        const double ma = set.mass[a];
        inverseMass_[a] = Vec::Constant(1.0 / ma);
        if (!isFluid(a)) {
            rhs_[a] = ma * set.velocity[a];
            inverseBlock_[a] = Mat::Identity() / ma;
            continue;
        }
        // finishRow left sum_b block(c_ab, r_ab) and the wall term here.
        rhs_[a] = ma * (set.velocity[a] - dt * rhs_[a]);
        inverseBlock_[a] = (Mat::Identity() - dt * inverseBlock_[a]).inverse() / ma;
        scratch_[a] = set.velocity[a];
        set.velocity[a] += dt * change_[a]; // warm start
    }
    operator_ = [&, dt, mirrored](const Vec* iterate, Vec* z) {
        const Vec* v = withGhosts(iterate, n);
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
            refreshGhosts(wallLinear_);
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
    const Result result = runKrylov(set, walls);
    refreshGhosts(set.velocity);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t a = 0; a < m; ++a) {
        change_[a] = isFluid(a) ? Vec((set.velocity[a] - scratch_[a]) / dt) : Vec::Zero();
    }
    return result;
}

/// The pair-loop side of an implicit viscous step with the case's model (ImplicitViscosity's
/// beginRow, addPair, finishRow), for a solver's loop over the fluid particles' neighbours at
/// the step's positions.
template <int Dim, class Viscosity>
struct ImplicitRows {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    using Sums = typename ImplicitViscosity<Dim>::RowSums;
    ImplicitViscosity<Dim>& implicit;
    const Viscosity& model;
    const particles::ParticleSet<Dim>& set;

    Sums begin(std::size_t a) const { return implicit.beginRow(a); }
    void addPair(Sums& row, double rhoa, const Vec& rab, double r2, double F, std::size_t b) const {
        implicit.addPair(row, model, set, rhoa, rab, r2, F, b);
    }
    void finish(const Sums& row, std::size_t a) const { implicit.finishRow(row, a); }
};

/// Calls f(the warm start of the set's n particles) with an implicit viscous step, f() without
/// one: what a parallel run's particles carry to their new ranks and to their ghosts besides
/// their own fields (ParallelParticles' distribute, migrate, appendGhosts, removeEscaped).
template <int Dim, class F>
void withWarmStart(ImplicitViscosity<Dim>* implicit, std::size_t n, F&& f) {
    if (implicit) {
        f(implicit->warmStart(n));
    } else {
        f();
    }
}

/// No implicit viscous step: no rows to form.
struct NoImplicitRows {
    struct Sums {};
    Sums begin(std::size_t) const { return {}; }
    template <class Vec>
    void addPair(Sums&, double, const Vec&, double, double, std::size_t) const {}
    void finish(const Sums&, std::size_t) const {}
};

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

/// Calls f(viscosity, rows) with the viscous terms of a solver's pair loop, each with its own
/// type: without an implicit step (implicit null), the case's model and NoImplicitRows; with
/// one, NoViscosity (the step applies the viscosity, not the loop) and the model's ImplicitRows.
template <int Dim, class F>
decltype(auto) withViscousTerms(const models::ViscosityModel& model,
                                ImplicitViscosity<Dim>* implicit,
                                const particles::ParticleSet<Dim>& set, F&& f) {
    return models::withViscosity(model, [&](const auto& viscosity) -> decltype(auto) {
        using Model = std::decay_t<decltype(viscosity)>;
        // (A model that is not linear is never implicit: createViscosity refuses it.)
        if constexpr (Model::linear && !std::is_same_v<Model, models::NoViscosity>) {
            if (implicit) {
                return f(models::NoViscosity{},
                         ImplicitRows<Dim, Model>{*implicit, viscosity, set});
            }
        }
        return f(viscosity, NoImplicitRows{});
    });
}

/// The implicit viscous step with the case's model, its rows formed by a solver's pair loop
/// (ImplicitRows). A model that is not linear never comes here: models::createViscosity refuses
/// solution: implicit with it.
template <int Dim>
typename ImplicitViscosity<Dim>::Result
solveFormedRows(ImplicitViscosity<Dim>& implicit, const models::ViscosityModel& model,
                particles::ParticleSet<Dim>& set, const particles::NeighbourSearch<Dim>& search,
                typename ImplicitViscosity<Dim>::WallVelocity walls, double dt) {
    return models::withViscosity(
        model, [&](const auto& viscosity) -> typename ImplicitViscosity<Dim>::Result {
            using Model = std::decay_t<decltype(viscosity)>;
            if constexpr (Model::linear) {
                return implicit.solveRows(set, search, viscosity, walls, dt);
            } else {
                throw std::logic_error(std::string("viscosity model ") + Model::name +
                                       " cannot be solved implicitly");
            }
        });
}

} // namespace sluice::solvers
