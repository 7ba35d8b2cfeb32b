# SPDX-License-Identifier: Apache-2.0
add_executable(wcsphSolver wcsphSolver.cpp)
target_link_libraries(wcsphSolver PRIVATE sluice::solvers)
sluice_set_warnings(wcsphSolver)
install(TARGETS wcsphSolver RUNTIME DESTINATION bin COMPONENT applications)
