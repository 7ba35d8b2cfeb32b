# SPDX-License-Identifier: Apache-2.0
sluice_unit_test(kernels test_Kernels.cpp test_LatticeStability.cpp)
