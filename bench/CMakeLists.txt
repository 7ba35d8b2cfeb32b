# SPDX-License-Identifier: Apache-2.0
# Benchmarks: run by hand (see bench/README.md); never part of the test suite.
add_executable(neighbourSearch neighbourSearch.cpp)
target_link_libraries(neighbourSearch PRIVATE sluice::particles)
sluice_set_warnings(neighbourSearch)

add_executable(wcsphDamBreak3D wcsphDamBreak3D.cpp)
target_link_libraries(wcsphDamBreak3D PRIVATE sluice::solvers)
sluice_set_warnings(wcsphDamBreak3D)

add_executable(iisphDamBreak3D iisphDamBreak3D.cpp)
target_link_libraries(iisphDamBreak3D PRIVATE sluice::solvers)
sluice_set_warnings(iisphDamBreak3D)

add_executable(wcsphIntegrators wcsphIntegrators.cpp)
target_link_libraries(wcsphIntegrators PRIVATE sluice::solvers)
sluice_set_warnings(wcsphIntegrators)

add_executable(memoryBandwidth memoryBandwidth.cpp)
target_link_libraries(memoryBandwidth PRIVATE OpenMP::OpenMP_CXX)
sluice_set_warnings(memoryBandwidth)
