# SPDX-License-Identifier: Apache-2.0
add_library(sluice_particles NeighbourSearch.cpp)
add_library(sluice::particles ALIAS sluice_particles)
target_include_directories(sluice_particles PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                           $<INSTALL_INTERFACE:include/sluice>)
target_link_libraries(sluice_particles PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
sluice_set_warnings(sluice_particles)
