// SPDX-License-Identifier: Apache-2.0
// bench/neighbourSearch: cell-list builds per second and neighbour pairs per second for a 3D
// lattice at h/dx = 1.3 (support radius 2.6 dx, the Wendland C2 default), with peak memory.
//
//   build/release/bench/neighbourSearch [particles ...]     (default: 100000 1000000)
//
// Particles sit on a cubic lattice, each moved by a random 10 % of dx, then put in cell order
// (as the solvers keep them). Threads: OMP_NUM_THREADS.

#include "particles/NeighbourSearch.hpp"

#include "BenchUtil.hpp"
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

using namespace sluice::particles;
namespace bench = sluice::bench;
using Vec = Eigen::Vector3d;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

void run(std::size_t target) {
    const double dx = 0.01;
    const double radius = 2.0 * 1.3 * dx;
    const auto side =
        static_cast<std::size_t>(std::llround(std::cbrt(static_cast<double>(target))));
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> jitter(-0.1 * dx, 0.1 * dx);
    std::vector<Vec> x;
    x.reserve(side * side * side);
    for (std::size_t k = 0; k < side; ++k) {
        for (std::size_t j = 0; j < side; ++j) {
            for (std::size_t i = 0; i < side; ++i) {
                x.emplace_back(i * dx + jitter(rng), j * dx + jitter(rng), k * dx + jitter(rng));
            }
        }
    }
    NeighbourSearch<3> search(radius);
    search.build(x);
    std::vector<Vec> sorted(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        sorted[i] = x[search.cellOrder()[i]];
    }
    x.swap(sorted);
    search.findNeighbours(x); // warm-up: buffers reach their size

    const int builds = x.size() > 500000 ? 5 : 20;
    auto t0 = Clock::now();
    for (int r = 0; r < builds; ++r) {
        search.build(x);
    }
    const double buildTime = seconds(t0, Clock::now()) / builds;
    t0 = Clock::now();
    for (int r = 0; r < builds; ++r) {
        search.findNeighbours(x);
    }
    const double listTime = seconds(t0, Clock::now()) / builds;
    const double pairs = 0.5 * static_cast<double>(search.entryCount());
    std::printf("%9zu particles  %d threads  %.1f neighbours/particle\n", x.size(),
                omp_get_max_threads(), 2.0 * pairs / static_cast<double>(x.size()));
    std::printf("  cell-list build      %8.2f ms   %8.1f builds/s\n", 1e3 * buildTime,
                1.0 / buildTime);
    std::printf(
        "  build + lists        %8.2f ms   %8.1f builds/s   %.3g pairs/s   %.3g particles/s\n",
        1e3 * listTime, 1.0 / listTime, pairs / listTime, static_cast<double>(x.size()) / listTime);
    std::printf(
        "  search memory        %8.1f MiB  (%.0f bytes/particle); peak RSS so far %.1f MiB\n",
        static_cast<double>(search.memoryBytes()) / (1024.0 * 1024.0),
        static_cast<double>(search.memoryBytes()) / static_cast<double>(x.size()),
        bench::peakMemoryMiB());
}

} // namespace

int main(int argc, char** argv) {
    std::vector<std::size_t> sizes;
    for (int i = 1; i < argc; ++i) {
        sizes.push_back(static_cast<std::size_t>(std::atof(argv[i])));
    }
    if (sizes.empty()) {
        sizes = {100000, 1000000};
    }
    for (const auto n : sizes) {
        run(n);
    }
    return 0;
}
