# Test suites mirror the source tree: tests/<folder>/ tests <folder>/; tests/support is
# the helper library they share, tests/apps the CLI tests of the built binary.
add_subdirectory(support)
foreach(component common sim_bridge raycast dataset core_model comm server agent jobs apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
# The libFuzzer targets live in their own clang tree (preset fuzz); ctest runs them here.
include(fuzz/fuzz_tests.cmake)
