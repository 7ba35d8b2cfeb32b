sluice_unit_test(kernels test_placeholder.cpp)
