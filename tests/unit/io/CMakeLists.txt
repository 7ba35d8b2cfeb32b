sluice_unit_test(io test_placeholder.cpp)
