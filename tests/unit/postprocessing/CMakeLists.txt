# SPDX-License-Identifier: Apache-2.0
sluice_unit_test(postprocessing test_FunctionObjects.cpp)
