sluice_unit_test(core test_Dictionary.cpp test_Registry.cpp test_Time.cpp)
