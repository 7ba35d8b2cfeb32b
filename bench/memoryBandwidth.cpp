// SPDX-License-Identifier: Apache-2.0
// memoryBandwidth: the sustained memory bandwidth of this machine, by the four loops of
// McCalpin's STREAM benchmark (copy, scale, add, triad; McCalpin 1995, "Memory bandwidth and
// machine balance in current high performance computers", IEEE TCCA Newsletter), written here
// for the figures of bench/README.md: the pair loops' traffic per step against the hardware's.
//
//   OMP_NUM_THREADS=2 build/release/bin/memoryBandwidth          arrays of 2^24 doubles (128 MiB)
//   OMP_NUM_THREADS=2 build/release/bin/memoryBandwidth 22        2^22 (32 MiB): a cache's rate
//
// Each loop runs 10 times over arrays far larger than the caches; the best time counts, and
// the bytes are those the loop reads and writes (STREAM's count: a store is one transfer, not
// the two that a write-allocate cache makes). Prints GB/s per loop for 1 thread and for all.

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

double seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// Best of `repeats` runs of loop(), in seconds.
template <class F>
double best(int repeats, F&& loop) {
    double fastest = 1e300;
    for (int r = 0; r < repeats; ++r) {
        const double start = seconds();
        loop();
        fastest = std::min(fastest, seconds() - start);
    }
    return fastest;
}

void run(int threads, std::ptrdiff_t n) {
    omp_set_num_threads(threads);
    std::vector<double> a(static_cast<std::size_t>(n));
    std::vector<double> b(static_cast<std::size_t>(n));
    std::vector<double> c(static_cast<std::size_t>(n));
    // First touch by the threads that use the pages.
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        a[i] = 1.0;
        b[i] = 2.0;
        c[i] = 0.0;
    }
    const double s = 3.0;
    const int repeats = 10;
    double* const pa = a.data();
    double* const pb = b.data();
    double* const pc = c.data();
    const double copy = best(repeats, [&] {
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            pc[i] = pa[i];
        }
    });
    const double scale = best(repeats, [&] {
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            pb[i] = s * pc[i];
        }
    });
    const double add = best(repeats, [&] {
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            pc[i] = pa[i] + pb[i];
        }
    });
    const double triad = best(repeats, [&] {
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            pa[i] = pb[i] + s * pc[i];
        }
    });
    const double word = static_cast<double>(n) * sizeof(double) * 1e-9;
    std::printf("  %d thread%s  copy %6.1f GB/s  scale %6.1f GB/s  add %6.1f GB/s  triad %6.1f "
                "GB/s\n",
                threads, threads == 1 ? " " : "s", 2 * word / copy, 2 * word / scale,
                3 * word / add, 3 * word / triad);
    // Keeps the loops from being removed as dead code.
    if (pa[n / 2] < 0.0) {
        std::printf("unexpected\n");
    }
}

} // namespace

int main(int argc, char** argv) {
    const int log2n = argc > 1 ? std::atoi(argv[1]) : 24;
    if (log2n < 10 || log2n > 31) {
        std::fprintf(stderr,
                     "memoryBandwidth: the argument is log2 of the array length, 10 to 31\n");
        return 1;
    }
    const std::ptrdiff_t n = std::ptrdiff_t{1} << log2n;
    const int all = omp_get_max_threads();
    std::printf("memoryBandwidth: 3 arrays of %td doubles (%.0f MiB each)\n", n,
                static_cast<double>(n) * sizeof(double) / 1048576.0);
    run(1, n);
    if (all > 1) {
        run(all, n);
    }
    return 0;
}
