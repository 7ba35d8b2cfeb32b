# SPDX-License-Identifier: Apache-2.0
add_executable(iisphSolver iisphSolver.cpp)
target_link_libraries(iisphSolver PRIVATE sluice::solvers)
sluice_set_warnings(iisphSolver)
install(TARGETS iisphSolver RUNTIME DESTINATION bin COMPONENT applications)
