// SPDX-License-Identifier: Apache-2.0
#pragma once
// ParticleSet: the particles of a case as a structure of arrays, one std::vector per field,
// in 2D or 3D. Hot loops index these arrays directly; reorder() puts the particles in cell order
// (NeighbourSearch::cellOrder) so that neighbours sit close in memory.

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace sluice::particles {

/// Permutes the particles' arrays one after the other through one buffer of one number per
/// particle: a field of numbers is gathered into it and copied back, a field of fixed-size Eigen
/// vectors one coefficient at a time (so the buffer never needs more than 8 bytes per particle).
/// It keeps its capacity, so a permutation every step allocates nothing after the first.
class GatherBuffer {
public:
    /// The new field[i] is the old field[order[i]]; `order` is a permutation, or a shorter list
    /// of the elements to keep.
    template <class T, class Index>
    void apply(std::vector<T>& field, const std::vector<Index>& order) {
        if constexpr (std::is_arithmetic_v<T>) {
            gather(field.data(), 1, order);
        } else {
            using Scalar = typename T::Scalar;
            static_assert(T::SizeAtCompileTime > 0 &&
                              sizeof(T) == sizeof(Scalar) * T::SizeAtCompileTime,
                          "a field of numbers or of fixed-size Eigen vectors");
            for (int c = 0; c < T::SizeAtCompileTime && !field.empty(); ++c) {
                gather(field.data()->data() + c, T::SizeAtCompileTime, order);
            }
        }
        field.resize(order.size());
    }

    std::size_t capacityBytes() const { return words_.capacity() * sizeof(Word); }

private:
    using Word = std::uint64_t;

    /// values[i * stride] = old values[order[i] * stride], for i < order.size().
    template <class Number, class Index>
    void gather(Number* values, std::ptrdiff_t stride, const std::vector<Index>& order) {
        static_assert(sizeof(Number) <= sizeof(Word) && std::is_trivially_copyable_v<Number>);
        words_.resize(std::max(words_.size(), order.size()));
        Word* const buffer = words_.data();
        const auto n = static_cast<std::ptrdiff_t>(order.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            std::memcpy(buffer + i, values + static_cast<std::ptrdiff_t>(order[i]) * stride,
                        sizeof(Number));
        }
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            std::memcpy(values + i * stride, buffer + i, sizeof(Number));
        }
    }

    std::vector<Word> words_;
};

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

    /// Permutes every field so that the new particle i is the old particle order[i], through
    /// `buffer` (which the caller's own per-particle arrays can share).
    template <class Index>
    void reorder(const std::vector<Index>& order, GatherBuffer& buffer) {
        if (order.size() != size()) {
            throw std::invalid_argument("ParticleSet::reorder: permutation of the wrong size");
        }
        gather(order, buffer);
    }
    template <class Index>
    void reorder(const std::vector<Index>& order) {
        GatherBuffer buffer;
        reorder(order, buffer);
    }

    /// Keeps the particles `kept` (indices, in the order given) and drops the others.
    void keep(const std::vector<std::size_t>& kept, GatherBuffer& buffer) {
        if (kept.size() > size()) {
            throw std::invalid_argument("ParticleSet::keep: more particles kept than there are");
        }
        gather(kept, buffer);
    }
    void keep(const std::vector<std::size_t>& kept) {
        GatherBuffer buffer;
        keep(kept, buffer);
    }

    /// Gives back what the fields hold beyond their size (a set filled by add()).
    void shrinkToFit() {
        forEachField([](auto& field) { field.shrink_to_fit(); });
    }

    /// Every field has the same length.
    bool consistent() const {
        const std::size_t n = size();
        return velocity.size() == n && density.size() == n && pressure.size() == n &&
               mass.size() == n && kind.size() == n && id.size() == n;
    }

private:
    template <class Index>
    void gather(const std::vector<Index>& order, GatherBuffer& buffer) {
        forEachField([&](auto& field) { buffer.apply(field, order); });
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
};

} // namespace sluice::particles
