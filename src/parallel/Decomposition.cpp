// SPDX-License-Identifier: Apache-2.0
#include "Decomposition.hpp"

#include <zoltan.h>

#include <algorithm>
#include <stdexcept>

namespace sluice::parallel {

struct ZoltanCallbacks {
    static int count(void* data, int* ierr) {
        const auto& d = *static_cast<const Decomposition*>(data);
        *ierr = ZOLTAN_OK;
        return static_cast<int>(d.points_.size() / static_cast<std::size_t>(d.dim_));
    }
    static void list(void* data, int, int, ZOLTAN_ID_PTR globalIds, ZOLTAN_ID_PTR localIds, int,
                     float*, int* ierr) {
        const auto& d = *static_cast<const Decomposition*>(data);
        const std::size_t n = d.points_.size() / static_cast<std::size_t>(d.dim_);
        for (std::size_t i = 0; i < n; ++i) {
            globalIds[i] = static_cast<ZOLTAN_ID_TYPE>(d.firstGlobalId_ + i);
            localIds[i] = static_cast<ZOLTAN_ID_TYPE>(i);
        }
        *ierr = ZOLTAN_OK;
    }
    static int dimensions(void* data, int* ierr) {
        *ierr = ZOLTAN_OK;
        return static_cast<const Decomposition*>(data)->dim_;
    }
    static void coordinates(void* data, int, int, int n, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR localIds,
                            int dim, double* out, int* ierr) {
        const auto& d = *static_cast<const Decomposition*>(data);
        for (int i = 0; i < n; ++i) {
            const auto k = static_cast<std::size_t>(localIds[i]) * static_cast<std::size_t>(dim);
            std::copy_n(d.points_.data() + k, dim, out + static_cast<std::ptrdiff_t>(i) * dim);
        }
        *ierr = ZOLTAN_OK;
    }
};

namespace {

void check(int status, const char* what) {
    if (status != ZOLTAN_OK && status != ZOLTAN_WARN) {
        throw std::runtime_error(std::string("Zoltan: ") + what + " failed");
    }
}

std::string zoltanName(const std::string& method) {
    if (method == "rcb") {
        return "RCB";
    }
    if (method == "rib") {
        return "RIB";
    }
    if (method == "hsfc") {
        return "HSFC";
    }
    throw std::invalid_argument("decomposition method '" + method +
                                "' is not one of rcb, rib, hsfc");
}

} // namespace

bool Decomposition::knowsMethod(const std::string& method) {
    return method == "rcb" || method == "rib" || method == "hsfc";
}

Decomposition::Decomposition(const Communicator& comm, int dim, const std::string& method)
    : comm_(comm)
    , dim_(dim) {
    if (dim != 2 && dim != 3) {
        throw std::invalid_argument("parallel::Decomposition: 2 or 3 dimensions");
    }
    const std::string name = zoltanName(method);
    float version = 0.0f;
    check(Zoltan_Initialize(0, nullptr, &version), "Zoltan_Initialize");
    zz_ = Zoltan_Create(comm_.handle());
    Zoltan_Set_Param(zz_, "DEBUG_LEVEL", "0");
    Zoltan_Set_Param(zz_, "LB_METHOD", name.c_str());
    Zoltan_Set_Param(zz_, "NUM_GID_ENTRIES", "1");
    Zoltan_Set_Param(zz_, "NUM_LID_ENTRIES", "1");
    Zoltan_Set_Param(zz_, "OBJ_WEIGHT_DIM", "0");
    Zoltan_Set_Param(zz_, "RETURN_LISTS", "EXPORT");
    Zoltan_Set_Param(zz_, "KEEP_CUTS", "1"); // for owner() and ranksTouching()
    Zoltan_Set_Param(zz_, "IMBALANCE_TOL", "1.02");
    Zoltan_Set_Num_Obj_Fn(zz_, &ZoltanCallbacks::count, this);
    Zoltan_Set_Obj_List_Fn(zz_, &ZoltanCallbacks::list, this);
    Zoltan_Set_Num_Geom_Fn(zz_, &ZoltanCallbacks::dimensions, this);
    Zoltan_Set_Geom_Multi_Fn(zz_, &ZoltanCallbacks::coordinates, this);
}

Decomposition::~Decomposition() {
    Zoltan_Destroy(&zz_);
}

std::vector<int> Decomposition::partition(std::span<const double> coordinates) {
    points_ = coordinates;
    const auto n = static_cast<std::int64_t>(coordinates.size() / static_cast<std::size_t>(dim_));
    std::int64_t before = 0;
    MPI_Exscan(&n, &before, 1, MPI_INT64_T, MPI_SUM, comm_.handle());
    firstGlobalId_ = comm_.rank() == 0 ? 0 : static_cast<std::size_t>(before);

    int changes = 0, gidEntries = 0, lidEntries = 0, imports = 0, exports = 0;
    ZOLTAN_ID_PTR importGlobal = nullptr, importLocal = nullptr;
    ZOLTAN_ID_PTR exportGlobal = nullptr, exportLocal = nullptr;
    int *importProcs = nullptr, *importParts = nullptr, *exportProcs = nullptr,
        *exportParts = nullptr;
    check(Zoltan_LB_Partition(zz_, &changes, &gidEntries, &lidEntries, &imports, &importGlobal,
                              &importLocal, &importProcs, &importParts, &exports, &exportGlobal,
                              &exportLocal, &exportProcs, &exportParts),
          "Zoltan_LB_Partition");
    Zoltan_LB_Free_Part(&importGlobal, &importLocal, &importProcs, &importParts);
    Zoltan_LB_Free_Part(&exportGlobal, &exportLocal, &exportProcs, &exportParts);
    points_ = {};
    cut_ = true;
    // Each point goes where owner() puts it, not where Zoltan's export lists do: the
    // partitioner may split points that lie on a cut (a lattice row) between its sides, while
    // owner() puts them all on one, and the halo needs every particle inside its rank's part.
    std::vector<int> destination(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < destination.size(); ++i) {
        destination[i] = owner(coordinates.data() + i * static_cast<std::size_t>(dim_));
    }
    return destination;
}

int Decomposition::owner(const double* x) const {
    if (!cut_) {
        throw std::logic_error("parallel::Decomposition::owner before partition()");
    }
    double p[3] = {x[0], x[1], dim_ == 3 ? x[2] : 0.0};
    int rank = -1;
    check(Zoltan_LB_Point_Assign(zz_, p, &rank), "Zoltan_LB_Point_Assign");
    return rank;
}

void Decomposition::ranksTouching(const double* lo, const double* hi,
                                  std::vector<int>& ranks) const {
    if (!cut_) {
        throw std::logic_error("parallel::Decomposition::ranksTouching before partition()");
    }
    ranks.resize(static_cast<std::size_t>(comm_.size()));
    int count = 0;
    check(Zoltan_LB_Box_Assign(zz_, lo[0], lo[1], dim_ == 3 ? lo[2] : 0.0, hi[0], hi[1],
                               dim_ == 3 ? hi[2] : 0.0, ranks.data(), &count),
          "Zoltan_LB_Box_Assign");
    ranks.resize(static_cast<std::size_t>(count));
}

} // namespace sluice::parallel
