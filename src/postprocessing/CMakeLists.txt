# SPDX-License-Identifier: Apache-2.0
# Function objects: measurements during the run, written to postProcessing/ (OpenFOAM's layout).
add_library(sluice_postprocessing FunctionObjects.cpp)
add_library(sluice::postprocessing ALIAS sluice_postprocessing)
target_include_directories(sluice_postprocessing PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                           $<INSTALL_INTERFACE:include/sluice>)
target_link_libraries(sluice_postprocessing PUBLIC
    sluice::core sluice::io sluice::particles sluice::models)
sluice_set_warnings(sluice_postprocessing)
