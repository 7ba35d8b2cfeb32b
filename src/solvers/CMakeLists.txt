# SPDX-License-Identifier: Apache-2.0
add_library(sluice_solvers
    common/CaseSetup.cpp
    common/Gmres.cpp
    common/ImplicitViscosity.cpp
    common/ParallelParticles.cpp
    common/RunLoop.cpp
    common/runSolver.cpp
    wcsph/WcsphSolver.cpp
    iisph/IisphSolver.cpp
)
add_library(sluice::solvers ALIAS sluice_solvers)
target_include_directories(sluice_solvers PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                           $<INSTALL_INTERFACE:include/sluice>)
target_link_libraries(sluice_solvers PUBLIC sluice::core sluice::io sluice::particles
                                            sluice::kernels sluice::models sluice::integration
                                            sluice::postprocessing sluice::parallel)
target_link_libraries(sluice_solvers PRIVATE SUNDIALS::sunlinsolpcg_shared SUNDIALS::sunlinsolspgmr_shared
                                             SUNDIALS::nvecopenmp_shared SUNDIALS::nvecmpiplusx_shared)
sluice_set_warnings(sluice_solvers)
