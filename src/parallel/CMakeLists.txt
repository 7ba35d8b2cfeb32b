# SPDX-License-Identifier: Apache-2.0
# Runs on MPI ranks: Open MPI, and Zoltan for partitioning and communication plans (Debian's
# libopenmpi-dev and libtrilinos-zoltan-dev).
add_library(sluice_parallel Communicator.cpp Decomposition.cpp Exchange.cpp)
add_library(sluice::parallel ALIAS sluice_parallel)
target_include_directories(sluice_parallel PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                           $<INSTALL_INTERFACE:include/sluice>)
target_include_directories(sluice_parallel SYSTEM PRIVATE ${Zoltan_INCLUDE_DIRS})
target_link_libraries(sluice_parallel PUBLIC MPI::MPI_CXX sluice::particles Eigen3::Eigen
                      OpenMP::OpenMP_CXX PRIVATE ${Zoltan_LIBRARIES})
sluice_set_warnings(sluice_parallel)
