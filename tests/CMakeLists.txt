# SPDX-License-Identifier: Apache-2.0
# Every test runs on SLUICE_TEST_THREADS OpenMP threads and claims that many of ctest's
# processors, so `ctest -j N` never runs more threads than N: two OpenMP runs side by side on
# two cores, each of two threads, spin against each other and take five times as long. At one
# thread each, `ctest -j 2` keeps both cores busy with two tests (the tsan preset uses 2, so that
# ThreadSanitizer sees the OpenMP loops run in parallel).
set(SLUICE_TEST_THREADS 1 CACHE STRING "OpenMP threads of each test (and its ctest PROCESSORS)")
set(SLUICE_TEST_OPENMP_ENV "OMP_NUM_THREADS=${SLUICE_TEST_THREADS}")

add_subdirectory(unit)
add_subdirectory(cases)
if(SLUICE_BUILD_VALIDATION)
    add_subdirectory(validation)
endif()
