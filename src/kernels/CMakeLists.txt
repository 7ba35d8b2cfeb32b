# SPDX-License-Identifier: Apache-2.0
# Header-only: kernels are value types inlined into the pair loops.
add_library(sluice_kernels INTERFACE)
add_library(sluice::kernels ALIAS sluice_kernels)
target_include_directories(sluice_kernels INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                           $<INSTALL_INTERFACE:include/sluice>)
target_compile_features(sluice_kernels INTERFACE cxx_std_20)
target_link_libraries(sluice_kernels INTERFACE sluice::core Eigen3::Eigen)
