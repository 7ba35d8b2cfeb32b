# SPDX-License-Identifier: Apache-2.0
add_executable(postProcess postProcess.cpp)
target_link_libraries(postProcess PRIVATE sluice::solvers)
sluice_set_warnings(postProcess)
install(TARGETS postProcess RUNTIME DESTINATION bin COMPONENT applications)
