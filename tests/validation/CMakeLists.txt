# SPDX-License-Identifier: Apache-2.0
# Validation: the tutorials against exact solutions and experiments, label "validation".

# sluice_validation_test(<name> <timeout seconds> <cost> <sources...>): one GoogleTest executable
# that runs solvers in-process on tutorial copies (ValidationCase.hpp). <cost> is about the
# seconds its longest test takes on one thread: ctest -j starts the costliest tests first, so that
# the longest does not start last.
function(sluice_validation_test name timeout cost)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE sluice::solvers sluice::generation GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE SLUICE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                SLUICE_RESULTS_DIR="${PROJECT_BINARY_DIR}/validation")
    sluice_set_warnings(${name})
    gtest_discover_tests(${name} PROPERTIES LABELS validation TIMEOUT ${timeout} COST ${cost}
                         ENVIRONMENT ${SLUICE_TEST_OPENMP_ENV} PROCESSORS ${SLUICE_TEST_THREADS}
                         DISCOVERY_TIMEOUT 60)
endfunction()

sluice_validation_test(test_validation_wcsph 600 95 test_wcsphHydrostaticTank.cpp
                       test_wcsphDamBreak.cpp test_wcsphPoiseuille.cpp
                       test_wcsphTensileCorrection.cpp test_damBreakShifting.cpp
                       test_modelOptions.cpp)
sluice_validation_test(test_validation_iisph 600 25 test_iisph.cpp)
sluice_validation_test(test_validation_viscosity 600 120 test_viscousPoiseuille.cpp test_arkode.cpp)
sluice_validation_test(test_validation_postprocessing 600 15 test_functionObjects.cpp
                       test_couette.cpp test_stokesPlate.cpp)
# Taylor-Green: the longest validation test (about 6 minutes on one thread), an executable alone.
sluice_validation_test(test_validation_taylorGreen 900 380 test_taylorGreen.cpp)
sluice_validation_test(test_validation_cavity 600 35 test_cavity.cpp)
sluice_validation_test(test_validation_ellipticalDrop 600 9 test_ellipticalDrop.cpp)
sluice_validation_test(test_validation_damBreak3D 600 30 test_damBreak3D.cpp)
# Water at rest with the defaults, and the lattice's stability under pressure (about 2 minutes).
sluice_validation_test(test_validation_tankAtRest 600 110 test_tankAtRest.cpp)
# The dam break against a wall (Buchner 2002, De Courcy et al. 2024): both solvers, about 45 s.
sluice_validation_test(test_validation_damBreakImpact 600 60 test_damBreakImpact.cpp)
