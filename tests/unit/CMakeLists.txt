# SPDX-License-Identifier: Apache-2.0
include(GoogleTest)

# sluice_unit_test(<library> <sources...>): one GoogleTest executable per library, label "unit".
function(sluice_unit_test library)
    set(target test_${library})
    add_executable(${target} ${ARGN})
    target_link_libraries(${target} PRIVATE sluice::${library} GTest::gtest_main)
    sluice_set_warnings(${target})
    gtest_discover_tests(${target} PROPERTIES LABELS unit ENVIRONMENT ${SLUICE_TEST_OPENMP_ENV}
                         PROCESSORS ${SLUICE_TEST_THREADS} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(kernels)
add_subdirectory(particles)
add_subdirectory(io)
add_subdirectory(generation)
add_subdirectory(solvers)
add_subdirectory(postprocessing)
add_subdirectory(models)
add_subdirectory(parallel)
