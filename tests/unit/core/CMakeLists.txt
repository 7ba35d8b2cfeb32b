# SPDX-License-Identifier: Apache-2.0
sluice_unit_test(core test_Dictionary.cpp test_Catalogue.cpp test_Memory.cpp test_Time.cpp
                 test_Parallel.cpp)
target_link_libraries(test_core PRIVATE OpenMP::OpenMP_CXX)
