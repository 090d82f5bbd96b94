coopsim_add_test_suite(NAME dataset LIBS coopsim_test_data ${PCL_LIBRARIES})
if(TARGET tests_dataset)
  # PCL's reader/writer are the reference the own PCD codec is checked against.
  target_include_directories(tests_dataset PRIVATE ${PCL_INCLUDE_DIRS})
endif()
