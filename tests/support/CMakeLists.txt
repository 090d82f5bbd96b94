# Helpers every suite shares (paths of the tree and the built binary, temporary
# folders, file reading, the real `coopsim` binary run or spawned as a child). A
# library, not copies in each suite; product code never links it.
add_library(coopsim_test_support STATIC src/paths.cpp src/files.cpp src/process.cpp
            src/temp_dir.cpp)
target_include_directories(coopsim_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(coopsim_test_support PRIVATE ${COOPSIM_WARNINGS})
target_compile_definitions(coopsim_test_support PRIVATE
  COOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" COOPSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(coopsim_test_support PUBLIC GTest::gtest nlohmann_json::nlohmann_json)

# A synthetic dataset in the OPV2V layout (two CAVs, boxes and masks made up, not cast)
# for the model, training and eval tests: test data, so it lives here and not in the
# product's dataset library.
add_library(coopsim_test_data STATIC data/synthetic_dataset.cpp)
target_include_directories(coopsim_test_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(coopsim_test_data PRIVATE ${COOPSIM_WARNINGS})
target_link_libraries(coopsim_test_data PUBLIC coopsim_dataset)
