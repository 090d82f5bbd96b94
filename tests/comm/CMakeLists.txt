coopsim_add_test_suite(NAME comm LIBS coopsim_comm TIMEOUT 60)
