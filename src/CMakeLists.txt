# SPDX-License-Identifier: Apache-2.0
# One library per folder, each with a sluice:: alias.
add_subdirectory(core)
add_subdirectory(kernels)
add_subdirectory(particles)
add_subdirectory(parallel)
add_subdirectory(models)
add_subdirectory(integration)
add_subdirectory(io)
add_subdirectory(generation)
add_subdirectory(postprocessing)
add_subdirectory(solvers)
