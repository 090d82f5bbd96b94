# coopsim: closed-loop cooperative perception on SUMO traffic.
# C is needed next to CXX: Cyclone's idlc_generate() emits .c files and PCL's
# config probes MPI_C through VTK (see DEPENDENCY-NOTES.md).
cmake_minimum_required(VERSION 3.25)
project(coopsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(COOPSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(COOPSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(COOPSIM_BUILD_BENCH "Build the benchmark programs" ON)
option(COOPSIM_FUZZ "Build only the libFuzzer targets of tests/fuzz (clang; preset fuzz)" OFF)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(cmake/coopsim.cmake)

# The fuzz tree (build/fuzz) is its own small build: the parsing sources under
# libFuzzer + ASan/UBSan, none of torch, Embree, PCL or SUMO (tests/fuzz/CMakeLists.txt).
if(COOPSIM_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
include(GoogleTest)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# --- Dependencies (Debian 12 packages; scripts/install.sh installs them) ------
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(pugixml REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
# cpp-httplib ships only a pkg-config file on Debian 12.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
find_package(Torch REQUIRED)
find_package(Libsumo REQUIRED)  # cmake/FindLibsumo.cmake
if(COOPSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(COOPSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# --- Components: one library per folder, dependencies point one way ----------
#   apps -> jobs -> agent, server
#   agent  -> sim_bridge, raycast, core_model, comm, dataset
#   server -> comm, dataset
#   core_model -> dataset;  every component -> common
foreach(component common sim_bridge raycast dataset core_model comm server agent jobs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
add_subdirectory(apps)

if(COOPSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(COOPSIM_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
