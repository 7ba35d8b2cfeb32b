sluice_unit_test(core test_placeholder.cpp)
