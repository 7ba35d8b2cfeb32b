# SPDX-License-Identifier: Apache-2.0
# The parallel library's tests run on 2, 3 and 4 MPI ranks of one OpenMP thread each (label
# "parallel"); --oversubscribe lets 3 and 4 ranks share 2 cores. Open MPI refuses root unless
# told twice (CI runs as root).
add_executable(test_parallel main.cpp test_Decomposition.cpp test_Halo.cpp)
target_link_libraries(test_parallel PRIVATE sluice::parallel GTest::gtest)
sluice_set_warnings(test_parallel)
foreach(ranks 1 2 3 4)
    add_test(NAME parallel.library.np${ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                     $<TARGET_FILE:test_parallel>)
    set(processors ${ranks})
    if(processors GREATER 2)
        set(processors 2)
    endif()
    set_tests_properties(parallel.library.np${ranks} PROPERTIES LABELS parallel TIMEOUT 300
                         PROCESSORS ${processors}
                         ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
endforeach()
