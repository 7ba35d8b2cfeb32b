// SPDX-License-Identifier: Apache-2.0
// core::orderedSum: the same bits on any number of threads, and the sum it claims to be.

#include "core/Parallel.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

using sluice::core::orderedSum;

namespace {

/// Terms of mixed sign and magnitude, so that adding them in another order changes the last bits.
std::vector<double> terms(std::size_t n) {
    std::mt19937_64 random(42);
    std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-20, 20);
    std::vector<double> t(n);
    for (auto& x : t) {
        x = std::ldexp(mantissa(random), exponent(random));
    }
    return t;
}

double sumOn(int threads, const std::vector<double>& t) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    const double s = orderedSum(static_cast<std::ptrdiff_t>(t.size()),
                                [&](std::ptrdiff_t i) { return t[static_cast<std::size_t>(i)]; });
    omp_set_num_threads(before);
    return s;
}

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

} // namespace

TEST(OrderedSum, GivesTheSameBitsOnOneTwoThreeAndSevenThreads) {
    for (const std::size_t n : {0UL, 1UL, 1023UL, 1024UL, 1025UL, 100000UL}) {
        const auto t = terms(n);
        const double one = sumOn(1, t);
        for (const int threads : {2, 3, 7}) {
            EXPECT_TRUE(sameBits(one, sumOn(threads, t)))
                << n << " terms: " << one << " on one thread, " << sumOn(threads, t) << " on "
                << threads;
        }
    }
}

TEST(OrderedSum, IsTheSumWithinRoundOff) {
    const auto t = terms(100000);
    long double exact = 0.0L;
    double scale = 0.0;
    for (const double x : t) {
        exact += x;
        scale += std::abs(x);
    }
    EXPECT_NEAR(sumOn(2, t), static_cast<double>(exact), 1e-15 * scale);
    // The order matters for these terms: a plain reversed sum differs in its last bits, so the
    // test above compares sums that could differ.
    double reversed = 0.0;
    for (auto it = t.rbegin(); it != t.rend(); ++it) {
        reversed += *it;
    }
    double forward = 0.0;
    for (const double x : t) {
        forward += x;
    }
    EXPECT_FALSE(sameBits(forward, reversed));
}
