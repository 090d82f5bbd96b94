coopsim_add_test_suite(NAME raycast LIBS coopsim_raycast embree TBB::tbb)
# The Embree error-callback test reaches the private device wrapper.
target_include_directories(tests_raycast PRIVATE ${PROJECT_SOURCE_DIR}/raycast/src)
