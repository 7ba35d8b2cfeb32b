# SPDX-License-Identifier: Apache-2.0
add_executable(checkCase checkCase.cpp)
target_link_libraries(checkCase PRIVATE sluice::solvers sluice::generation)
sluice_set_warnings(checkCase)
install(TARGETS checkCase RUNTIME DESTINATION bin COMPONENT applications)
