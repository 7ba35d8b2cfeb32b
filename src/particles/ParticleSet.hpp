// SPDX-License-Identifier: Apache-2.0
#pragma once
// ParticleSet: the particles of a case as a structure of arrays, one std::vector per field,
// in 2D or 3D. Hot loops index these arrays directly; reorder() puts the particles in cell order
// (NeighbourSearch::cellOrder) so that neighbours sit close in memory.

#include <Eigen/Core>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace sluice::particles {

/// Gathers `field` so that the new element i is the old element order[i], through `scratch`
/// (which keeps its capacity, so a permutation every step allocates nothing after the first).
/// `order` is a permutation, or a shorter list of the elements to keep.
template <class T>
void applyOrder(std::vector<T>& field, std::vector<T>& scratch,
                const std::vector<std::size_t>& order) {
    scratch.resize(order.size());
    const auto n = static_cast<std::ptrdiff_t>(order.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        scratch[i] = field[order[i]];
    }
    field.swap(scratch);
}

/// The `kind` array of the case format.
enum class Kind : std::int32_t { fluid = 0, wall = 1, movingWall = 2 };

template <int Dim>
class ParticleSet {
    static_assert(Dim == 2 || Dim == 3, "particles live in 2D or 3D");

public:
    using Vec = Eigen::Matrix<double, Dim, 1>;
    static constexpr int dimensions = Dim;

    std::vector<Vec> position;      ///< [m]
    std::vector<Vec> velocity;      ///< [m/s]
    std::vector<double> density;    ///< [kg/m^3]
    std::vector<double> pressure;   ///< gauge pressure [Pa]
    std::vector<double> mass;       ///< [kg]
    std::vector<std::int32_t> kind; ///< Kind as an integer (the file's Int32 array)
    std::vector<std::int64_t> id;   ///< unique and stable over a run

    std::size_t size() const { return position.size(); }
    bool empty() const { return position.empty(); }

    void reserve(std::size_t n) {
        forEachField([n](auto& field) { field.reserve(n); });
    }

    void resize(std::size_t n) {
        forEachField([n](auto& field) { field.resize(n); });
    }

    void add(const Vec& x, const Vec& v, double rho, double p, double m, Kind k, std::int64_t i) {
        position.push_back(x);
        velocity.push_back(v);
        density.push_back(rho);
        pressure.push_back(p);
        mass.push_back(m);
        kind.push_back(static_cast<std::int32_t>(k));
        id.push_back(i);
    }

    Kind kindOf(std::size_t i) const { return static_cast<Kind>(kind[i]); }

    /// Permutes every field so that the new particle i is the old particle order[i].
    /// Scratch buffers are kept, so a reorder every step allocates nothing after the first.
    void reorder(const std::vector<std::size_t>& order) {
        if (order.size() != size()) {
            throw std::invalid_argument("ParticleSet::reorder: permutation of the wrong size");
        }
        gather(order);
    }

    /// Keeps the particles `kept` (indices, in the order given) and drops the others.
    void keep(const std::vector<std::size_t>& kept) {
        if (kept.size() > size()) {
            throw std::invalid_argument("ParticleSet::keep: more particles kept than there are");
        }
        gather(kept);
    }

    /// Every field has the same length.
    bool consistent() const {
        const std::size_t n = size();
        return velocity.size() == n && density.size() == n && pressure.size() == n &&
               mass.size() == n && kind.size() == n && id.size() == n;
    }

private:
    void gather(const std::vector<std::size_t>& order) {
        applyOrder(position, scratchVec_, order);
        applyOrder(velocity, scratchVec_, order);
        applyOrder(density, scratchDouble_, order);
        applyOrder(pressure, scratchDouble_, order);
        applyOrder(mass, scratchDouble_, order);
        applyOrder(kind, scratchInt_, order);
        applyOrder(id, scratchId_, order);
    }

    template <class F>
    void forEachField(F&& f) {
        f(position);
        f(velocity);
        f(density);
        f(pressure);
        f(mass);
        f(kind);
        f(id);
    }

    std::vector<Vec> scratchVec_;
    std::vector<double> scratchDouble_;
    std::vector<std::int32_t> scratchInt_;
    std::vector<std::int64_t> scratchId_;
};

} // namespace sluice::particles
