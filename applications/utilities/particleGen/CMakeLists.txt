# SPDX-License-Identifier: Apache-2.0
add_executable(particleGen particleGen.cpp)
target_link_libraries(particleGen PRIVATE sluice::generation sluice::io sluice::core)
sluice_set_warnings(particleGen)
install(TARGETS particleGen RUNTIME DESTINATION bin COMPONENT applications)
