# SPDX-License-Identifier: Apache-2.0
sluice_unit_test(solvers test_ImplicitViscosity.cpp test_Outflow.cpp test_RunLoop.cpp
                 test_SumsInThePairLoops.cpp test_DecomposeDict.cpp)
target_compile_definitions(test_solvers PRIVATE SLUICE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
