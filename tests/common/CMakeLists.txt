coopsim_add_test_suite(NAME common LIBS coopsim_common)
