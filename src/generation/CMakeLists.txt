# SPDX-License-Identifier: Apache-2.0
add_library(sluice_generation ParticleGenerator.cpp RegionShapes.cpp Shapes.cpp SurfaceGeometry.cpp)
add_library(sluice::generation ALIAS sluice_generation)
target_include_directories(sluice_generation PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                           $<INSTALL_INTERFACE:include/sluice>)
target_link_libraries(sluice_generation PUBLIC sluice::core sluice::io sluice::particles sluice::models
    VTK::CommonCore VTK::CommonDataModel
    PRIVATE VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling VTK::IOGeometry VTK::IOLegacy
    VTK::IOPLY VTK::IOXML)
sluice_set_warnings(sluice_generation)
