# SPDX-License-Identifier: Apache-2.0
# Time integration: leapfrog and symplectic Euler (header-only), and SUNDIALS ARKODE's explicit
# Runge-Kutta tables over a particle state (ArkodeIntegrator, ParticleStateVector).
add_library(sluice_integration ArkodeIntegrator.cpp ParticleStateVector.cpp)
add_library(sluice::integration ALIAS sluice_integration)
target_include_directories(sluice_integration PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                           $<INSTALL_INTERFACE:include/sluice>)
target_link_libraries(sluice_integration PUBLIC sluice::particles
                                         PRIVATE SUNDIALS::arkode_shared OpenMP::OpenMP_CXX)
sluice_set_warnings(sluice_integration)
