coopsim_add_test_suite(NAME raycast LIBS coopsim_raycast coopsim_dataset embree TBB::tbb)
# The Embree error-callback test reaches the private device wrapper.
target_include_directories(tests_raycast PRIVATE ${PROJECT_SOURCE_DIR}/raycast/src)
# The whole suite again with every CPU-dispatched path capped (common/cpu_isa.hpp): the
# default caster and scene then run what a CPU without AVX-512 (avx2) or without AVX2
# (portable) runs, so those paths are tested on every machine, this one included.
foreach(isa portable avx2)
  add_test(NAME raycast_suite_max_isa_${isa} COMMAND tests_raycast --gtest_brief=1)
  set_tests_properties(raycast_suite_max_isa_${isa} PROPERTIES
    ENVIRONMENT COOPSIM_MAX_ISA=${isa} LABELS raycast TIMEOUT 300)
endforeach()
