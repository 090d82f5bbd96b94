# Shared build rules, so every component is built the same way.

set(COOPSIM_WARNINGS -Wall -Wextra -Wno-unused-parameter)
if(COOPSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# coopsim_add_component(NAME <folder> [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Builds coopsim_<folder> from <folder>/src/*.cpp (+ extra SOURCES), public headers in
# <folder>/include. Sources are globbed so each file-per-idea lands without editing here.
function(coopsim_add_component)
  cmake_parse_arguments(ARG "" "NAME" "PUBLIC_DEPS;PRIVATE_DEPS;SOURCES" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/src/*.c)
  list(APPEND srcs ${ARG_SOURCES})
  if(NOT srcs)
    message(STATUS "coopsim: component ${ARG_NAME} has no sources yet, skipped")
    return()
  endif()
  set(target coopsim_${ARG_NAME})
  add_library(${target} STATIC ${srcs})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(${target} PRIVATE ${COOPSIM_WARNINGS})
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# coopsim_add_test_suite(NAME <folder> LIBS ... [TIMEOUT s] [PROCESSORS n]): one
# GoogleTest binary per folder of tests/, built from tests/<folder>/*_test.cpp, each test
# registered with ctest. PROCESSORS: the cores each of its tests keeps busy (ctest -j N
# runs tests side by side only while their sum fits N): 2 for the suites whose tests
# start several processes that each want a core (a run, its agents, SUMO, DDS peers),
# so that on the 2-core machine they run alone and their deadlines stay honest.
function(coopsim_add_test_suite)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT;PROCESSORS" "LIBS;SOURCES" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  list(APPEND srcs ${ARG_SOURCES})
  if(NOT srcs)
    return()
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  if(NOT ARG_PROCESSORS)
    set(ARG_PROCESSORS 1)
  endif()
  set(target tests_${ARG_NAME})
  add_executable(${target} ${srcs})
  target_compile_options(${target} PRIVATE ${COOPSIM_WARNINGS})
  # Test code at -O1 in the optimised builds: the tests are 44% of a clean build's
  # compile time, -O3 costs them ~25% more than -O1 (gtest and JSON templates), and what
  # they test, the libraries, stays at the build type's level. -O1, not -O0: test
  # bodies loop over clouds and grids themselves.
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} coopsim_test_support GTest::gtest
                        GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    COOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    COOPSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS ${ARG_NAME} PROCESSORS ${ARG_PROCESSORS})
endfunction()

# coopsim_add_benchmark(NAME target SOURCES ... LIBS ...): one benchmark program, built
# like the rest (warnings, COOPSIM_SOURCE_DIR for scenario paths).
function(coopsim_add_benchmark)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_compile_options(${ARG_NAME} PRIVATE ${COOPSIM_WARNINGS})
  target_compile_definitions(${ARG_NAME} PRIVATE COOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS})
endfunction()

# coopsim_add_benchmarks(LIBS ...): bench_<name> for every *_bench.cpp in this folder.
function(coopsim_add_benchmarks)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
  foreach(src ${srcs})
    get_filename_component(name ${src} NAME_WE)
    coopsim_add_benchmark(NAME bench_${name} SOURCES ${src} LIBS ${ARG_LIBS})
  endforeach()
endfunction()
