# SPDX-License-Identifier: Apache-2.0
# Physical models, header-only: they inline into the solvers' pair loops.
add_library(sluice_models INTERFACE)
add_library(sluice::models ALIAS sluice_models)
target_include_directories(sluice_models INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                           $<INSTALL_INTERFACE:include/sluice>)
target_compile_features(sluice_models INTERFACE cxx_std_20)
target_link_libraries(sluice_models INTERFACE sluice::core sluice::particles sluice::kernels)
