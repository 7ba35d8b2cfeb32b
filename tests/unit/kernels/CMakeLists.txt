sluice_unit_test(kernels test_Kernels.cpp)
