# SPDX-License-Identifier: Apache-2.0
sluice_unit_test(solvers test_ImplicitViscosity.cpp test_Outflow.cpp test_RunLoop.cpp
                 test_SumsInThePairLoops.cpp)
