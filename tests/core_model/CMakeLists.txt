coopsim_add_test_suite(NAME core_model LIBS coopsim_core_model coopsim_test_data ${TORCH_LIBRARIES} TIMEOUT 300)
if(TARGET tests_core_model)
  # White-box tests reach the private torch modules; they share torch's PCH.
  target_include_directories(tests_core_model PRIVATE ${PROJECT_SOURCE_DIR}/core_model/src)
  target_precompile_headers(tests_core_model PRIVATE ${PROJECT_SOURCE_DIR}/core_model/src/torch_pch.hpp)
endif()
