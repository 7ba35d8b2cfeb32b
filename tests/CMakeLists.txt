# SPDX-License-Identifier: Apache-2.0
add_subdirectory(unit)
add_subdirectory(cases)
add_subdirectory(validation)
