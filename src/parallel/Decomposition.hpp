// SPDX-License-Identifier: Apache-2.0
#pragma once
// Decomposition: which rank owns which part of space, from Zoltan's geometric partitioners
// (recursive coordinate bisection "rcb", recursive inertial bisection "rib", the Hilbert
// space-filling curve "hsfc"; Boman et al., Zoltan User's Guide, Sandia). partition() cuts
// space so that each rank holds about the same weight of points and says where each of this
// rank's points goes; the cuts are kept, so that afterwards any point has an owner (owner())
// and any box the ranks whose parts it touches (ranksTouching(): the halo's question).
//
// system/decomposeDict (doc/parallel.md):
//   method      rcb;    // rcb (default), rib or hsfc
//   maxImbalance 1.1;   // repartition when the largest rank's particles / the mean exceed it

#include "parallel/Communicator.hpp"

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

struct Zoltan_Struct;

namespace sluice::parallel {

class Decomposition {
public:
    /// `method`: rcb, rib or hsfc (anything else is std::invalid_argument); `dim`: 2 or 3.
    Decomposition(const Communicator& comm, int dim, const std::string& method);
    ~Decomposition();
    Decomposition(const Decomposition&) = delete;
    Decomposition& operator=(const Decomposition&) = delete;

    static bool knowsMethod(const std::string& method);

    /// New cuts for this rank's points (`coordinates`: dim numbers per point), collectively;
    /// the rank each point now belongs to, its owner() by the new cuts (so the points of a
    /// lattice plane that a cut meets all go to one side).
    std::vector<int> partition(std::span<const double> coordinates);
    /// The rank whose part holds x (dim numbers), by the last cuts.
    int owner(const double* x) const;
    /// Every rank whose part touches the box [lo, hi] (dim numbers each), by the last cuts.
    void ranksTouching(const double* lo, const double* hi, std::vector<int>& ranks) const;

    int dimensions() const { return dim_; }
    const Communicator& communicator() const { return comm_; }

private:
    Communicator comm_;
    int dim_;
    Zoltan_Struct* zz_ = nullptr;
    bool cut_ = false;
    // What Zoltan's callbacks read during partition().
    std::span<const double> points_;
    std::size_t firstGlobalId_ = 0;
    friend struct ZoltanCallbacks;
};

} // namespace sluice::parallel
