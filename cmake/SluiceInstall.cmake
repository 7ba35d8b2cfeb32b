# SPDX-License-Identifier: Apache-2.0
# What `cmake --install` puts into a prefix, by component, in OpenFOAM's layout (a prefix that
# works when copied elsewhere: etc/bashrc finds it from its own place):
#   applications  bin/                 the solvers and utilities (./Allwmake installs only these,
#                                      into the source tree)
#   data          etc/ tutorials/ doc/ refdata/ README.md LICENSE CHANGELOG.md
#   development   include/sluice/ lib/ lib/cmake/Sluice/   find_package(Sluice) gives the
#                                      libraries as sluice::core, sluice::solvers, ...
#   paraview      lib/paraview-python/ ParaView's Python modules that ./Allwmake unpacked, for
#                                      etc/paraview/pvpython (about 100 MB)
#
#   cmake --install build/release --prefix /opt/sluice                         everything
#   cmake --install build/release --prefix /opt/sluice --component development only the libraries

set(sluice_libraries sluice_core sluice_particles sluice_kernels sluice_models sluice_io
    sluice_integration sluice_postprocessing sluice_solvers sluice_generation sluice_parallel)
foreach(library IN LISTS sluice_libraries)
    string(REPLACE "sluice_" "" short ${library})
    set_target_properties(${library} PROPERTIES EXPORT_NAME ${short})
endforeach()
install(TARGETS ${sluice_libraries} EXPORT SluiceTargets
        ARCHIVE DESTINATION lib COMPONENT development
        INCLUDES DESTINATION include/sluice)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/ DESTINATION include/sluice COMPONENT development
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT SluiceTargets NAMESPACE sluice:: DESTINATION lib/cmake/Sluice
        COMPONENT development)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/SluiceConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/SluiceConfig.cmake
                              INSTALL_DESTINATION lib/cmake/Sluice)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/SluiceConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/SluiceConfig.cmake ${PROJECT_BINARY_DIR}/SluiceConfigVersion.cmake
        DESTINATION lib/cmake/Sluice COMPONENT development)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/etc/ DESTINATION etc COMPONENT data USE_SOURCE_PERMISSIONS
        PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tutorials/ DESTINATION tutorials COMPONENT data
        USE_SOURCE_PERMISSIONS PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/doc/ DESTINATION doc COMPONENT data)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/refdata/ DESTINATION refdata COMPONENT data)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE
              ${PROJECT_SOURCE_DIR}/CHANGELOG.md DESTINATION . COMPONENT data)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/build/paraview-python/ DESTINATION lib/paraview-python
        COMPONENT paraview USE_SOURCE_PERMISSIONS OPTIONAL)
