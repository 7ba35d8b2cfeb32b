// SPDX-License-Identifier: Apache-2.0
#pragma once
// orderedSum: a parallel sum whose rounding does not depend on which thread finishes first. An
// OpenMP reduction(+) adds the threads' partial sums in an unspecified order, so with three or
// more threads (or two, into a running total) the last bits can differ from run to run; where
// a sum decides something (an iteration count, a step size) a restarted run would then not be
// the run that was not stopped. Here each thread's partial sum over its static share of the
// range goes into its own slot, and the slots are added in thread order: the same result for the
// same thread count, every time.

#include <omp.h>

#include <cstddef>
#include <vector>

namespace sluice::core {

/// sum of term(i) for i in [0, count), in parallel.
template <class Term>
double orderedSum(std::ptrdiff_t count, Term&& term) {
    std::vector<double> partial(static_cast<std::size_t>(omp_get_max_threads()), 0.0);
#pragma omp parallel num_threads(static_cast <int>(partial.size()))
    {
        double s = 0.0;
#pragma omp for schedule(static)
        for (std::ptrdiff_t i = 0; i < count; ++i) {
            s += term(i);
        }
        partial[static_cast<std::size_t>(omp_get_thread_num())] = s;
    }
    double total = 0.0;
    for (const double p : partial) {
        total += p;
    }
    return total;
}

} // namespace sluice::core
