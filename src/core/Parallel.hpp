// SPDX-License-Identifier: Apache-2.0
#pragma once
// orderedSum: a parallel sum whose rounding depends neither on which thread finishes first nor
// on how many threads there are. An OpenMP reduction(+) adds the threads' partial sums in an
// unspecified order, so the last bits can differ from run to run, and a sum split by thread
// differs between thread counts; where a sum decides something (an iteration count, a step
// size) a restarted run would then not be the run that was not stopped, and a run on two
// threads not the run on one. Here the range is cut into blocks of a fixed length, each summed
// in order by one thread, and the blocks' sums are added in block order: the same result on any
// number of threads, every time (tests/cases/threads).

#include <cstddef>
#include <vector>

namespace sluice::core {

/// sum of term(i) for i in [0, count), in parallel.
template <class Term>
double orderedSum(std::ptrdiff_t count, Term&& term) {
    constexpr std::ptrdiff_t block = 1024;
    const std::ptrdiff_t blocks = (count + block - 1) / block;
    std::vector<double> partial(static_cast<std::size_t>(blocks > 0 ? blocks : 0), 0.0);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t b = 0; b < blocks; ++b) {
        const std::ptrdiff_t end = b + 1 < blocks ? (b + 1) * block : count;
        double s = 0.0;
        for (std::ptrdiff_t i = b * block; i < end; ++i) {
            s += term(i);
        }
        partial[static_cast<std::size_t>(b)] = s;
    }
    double total = 0.0;
    for (const double p : partial) {
        total += p;
    }
    return total;
}

} // namespace sluice::core
