# SPDX-License-Identifier: Apache-2.0
add_executable(listTimes listTimes.cpp)
target_link_libraries(listTimes PRIVATE sluice::io sluice::core)
sluice_set_warnings(listTimes)
install(TARGETS listTimes RUNTIME DESTINATION bin COMPONENT applications)
