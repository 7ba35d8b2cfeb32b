# SPDX-License-Identifier: Apache-2.0
add_subdirectory(utilities/particleGen)
add_subdirectory(utilities/checkCase)
add_subdirectory(utilities/postProcess)
add_subdirectory(utilities/listTimes)
add_subdirectory(utilities/reconstructCase)
add_subdirectory(solvers/wcsphSolver)
add_subdirectory(solvers/iisphSolver)
