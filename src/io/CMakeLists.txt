# SPDX-License-Identifier: Apache-2.0
add_library(sluice_io
    FluidProperties.cpp
    ParticleFile.cpp
    SphDict.cpp
    TimeDirectories.cpp
)
add_library(sluice::io ALIAS sluice_io)
target_include_directories(sluice_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                           $<INSTALL_INTERFACE:include/sluice>)
target_link_libraries(sluice_io
    PUBLIC sluice::core sluice::particles sluice::kernels sluice::models VTK::CommonCore
    VTK::CommonDataModel
    PRIVATE VTK::IOCore VTK::IOXML VTK::IOXMLParser)
sluice_set_warnings(sluice_io)
