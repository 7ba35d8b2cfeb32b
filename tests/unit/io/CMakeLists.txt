sluice_unit_test(io test_io.cpp)
