// SPDX-License-Identifier: Apache-2.0
#pragma once
// particles.vtp: VTK XML PolyData with one vertex cell per particle, written and read with VTK's
// own XML writer and reader (binary appended, zlib-compressed). Arrays, by the case format:
//   velocity (3, Float64)  density, pressure, mass (1, Float64)  kind (1, Int32)  id (1, Int64)
// Field data: TimeValue, particleSpacing. Points are 3D, with z = 0 in 2D cases.

#include "particles/ParticleSet.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sluice::io {

/// An extra per-particle array a solver may write (acceleration, neighbour count, ...).
struct ExtraArray {
    std::string name;
    int components = 1;
    std::vector<double> values; ///< size() * components, particle-major
};

/// A region of system/particleDict: particleGen gives its particles the ids
/// firstId ... firstId + count - 1. Written as the field array `region:<name>` (two values).
struct RegionRange {
    std::string name;
    std::int64_t firstId = 0;
    std::int64_t count = 0;
    bool contains(std::int64_t id) const { return id >= firstId && id < firstId + count; }
};

/// What a solver writes beside the contract: per-particle arrays and single field values
/// (soundSpeed, ...), and the regions particleGen made. Read back on restart, so that a
/// restarted run continues bit for bit.
struct Extras {
    std::vector<ExtraArray> arrays;
    std::map<std::string, double> fieldValues;
    std::map<std::string, std::string> fieldStrings; ///< written only (kernel: its name)
    /// Written as the field arrays region:<name>, and for ParaView's Threshold as the point
    /// array `region` (Int32: the index in this list of the region holding the particle's id,
    /// -1 for none) with the field array `regionNames` (strings, in the same order).
    std::vector<RegionRange> regions;

    const ExtraArray* array(const std::string& name) const {
        for (const auto& a : arrays) {
            if (a.name == name) {
                return &a;
            }
        }
        return nullptr;
    }
};

template <int Dim>
struct ParticleFile {
    particles::ParticleSet<Dim> particles;
    double time = 0.0;
    std::optional<double> particleSpacing; ///< [m], when the file records it
    Extras extras;                         ///< every other array and field value in the file
};

/// Writes `file` (the caller makes it appear atomically; see TimeDirectories).
template <int Dim>
void writeParticleFile(const std::filesystem::path& file, const particles::ParticleSet<Dim>& set,
                       double time, double particleSpacing, const Extras& extras = {});

/// A parallel run's share of a time directory: the first `count` particles of `set` as piece
/// `piece` of `pieces`, <dir>/<stem>_<piece>.vtp beside `file` (<dir>/<stem>.pvtp), and with
/// piece 0 also `file` itself, the summary that lists every piece (VTK's parallel XML writer),
/// which ParaView opens as one data set.
template <int Dim>
void writeParticlePiece(const std::filesystem::path& file, const particles::ParticleSet<Dim>& set,
                        std::size_t count, double time, double particleSpacing,
                        const Extras& extras, int piece, int pieces);
/// <dir>/<stem>_<piece>.vtp for the summary <dir>/<stem>.pvtp.
std::filesystem::path pieceFile(const std::filesystem::path& summary, int piece);

/// Reads and checks `file`: every contract array with its component count, finite values,
/// positive mass and density, kind in {0, 1, 2}, unique ids, and z = 0 in 2D. Problems are
/// core::InputError naming the file, the array and the first bad particle. A .pvtp (a parallel
/// run's) is read as its pieces one after the other, each checked so, the ids over all.
template <int Dim>
ParticleFile<Dim> readParticleFile(const std::filesystem::path& file);

extern template void writeParticleFile<2>(const std::filesystem::path&,
                                          const particles::ParticleSet<2>&, double, double,
                                          const Extras&);
extern template void writeParticleFile<3>(const std::filesystem::path&,
                                          const particles::ParticleSet<3>&, double, double,
                                          const Extras&);
extern template ParticleFile<2> readParticleFile<2>(const std::filesystem::path&);
extern template ParticleFile<3> readParticleFile<3>(const std::filesystem::path&);

} // namespace sluice::io
