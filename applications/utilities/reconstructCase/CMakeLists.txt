# SPDX-License-Identifier: Apache-2.0
add_executable(reconstructCase reconstructCase.cpp)
target_link_libraries(reconstructCase PRIVATE sluice::io sluice::core)
sluice_set_warnings(reconstructCase)
install(TARGETS reconstructCase RUNTIME DESTINATION bin COMPONENT applications)
