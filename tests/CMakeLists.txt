# SPDX-License-Identifier: Apache-2.0
add_subdirectory(unit)
add_subdirectory(cases)
if(SLUICE_BUILD_VALIDATION)
    add_subdirectory(validation)
endif()
