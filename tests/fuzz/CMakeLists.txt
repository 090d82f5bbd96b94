# The fuzz tree (preset `fuzz`, build/fuzz): one libFuzzer binary per reader of
# untrusted bytes, built with clang from the parsing sources alone. Nothing here
# needs torch, Embree, PCL, libsumo or a DDS participant, so the tree configures in
# seconds and builds in a few minutes on 2 cores; the release tree's ctest runs the
# binaries (fuzz_tests.cmake, run_fuzzer.sh).
#
# Every object is instrumented for coverage (fuzzer-no-link) and checked by ASan and
# UBSan; UBSan does not recover, so undefined behaviour is a crash the fuzzer reports.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "coopsim: the fuzz preset needs clang++ (libFuzzer), got "
                      "${CMAKE_CXX_COMPILER_ID}: apt-get install clang libclang-rt-14-dev")
endif()

find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(pugixml REQUIRED)
find_package(CycloneDDS REQUIRED)  # the generated types and Cyclone's CDR reader only

include(${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake)
set(src ${PROJECT_SOURCE_DIR})
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_compile_options(-fsanitize=fuzzer-no-link ${sanitizers})
add_link_options(${sanitizers})

# common/ whole: small, and what every reader's errors and YAML go through.
file(GLOB common_srcs CONFIGURE_DEPENDS ${src}/common/src/*.cpp)
list(FILTER common_srcs EXCLUDE REGEX "build_info\\.cpp$")  # needs the release tree's commit header; no reader uses it
add_library(fuzz_common STATIC ${common_srcs})
target_include_directories(fuzz_common PUBLIC ${src}/common/include)
target_link_libraries(fuzz_common PUBLIC spdlog::spdlog yaml-cpp Threads::Threads
                      PRIVATE ZLIB::ZLIB)

# The sim_bridge sources that parse (TraCI replies, net/poly XML, manifests), without
# the SUMO transports, the process code or libsumo.
add_library(fuzz_sim_bridge STATIC
  ${src}/sim_bridge/src/traci_storage.cpp ${src}/sim_bridge/src/traci_reply.cpp
  ${src}/sim_bridge/src/world_state_decode.cpp
  ${src}/sim_bridge/src/net_xml.cpp ${src}/sim_bridge/src/net_reader.cpp
  ${src}/sim_bridge/src/poly_reader.cpp ${src}/sim_bridge/src/poly_geometry.cpp
  ${src}/sim_bridge/src/scenario_manifest.cpp ${src}/sim_bridge/src/net_version.cpp)
target_include_directories(fuzz_sim_bridge PUBLIC ${src}/sim_bridge/include ${src}/sim_bridge/src)
target_link_libraries(fuzz_sim_bridge PUBLIC fuzz_common pugixml::pugixml PRIVATE ZLIB::ZLIB)
# No installed SUMO to compare with: the version check parses the head and passes.
target_compile_definitions(fuzz_sim_bridge PRIVATE COOPSIM_SUMO_VERSION="")

# The manifest's lidar and connectivity sections, parsed by their owners.
add_library(fuzz_configs STATIC ${src}/raycast/src/lidar_config.cpp
                                ${src}/comm/src/connectivity_config.cpp)
target_include_directories(fuzz_configs PUBLIC ${src}/raycast/include ${src}/comm/include)
target_link_libraries(fuzz_configs PUBLIC fuzz_common)

# comm's receive path: Cyclone's generated descriptors, the C <-> plain conversion and
# the validation (no participant, reader or writer).
idlc_generate(TARGET fuzz_comm_idl FILES ${src}/comm/idl/coopsim_msgs.idl
  DEFAULT_EXTENSIBILITY final)
add_library(fuzz_comm STATIC ${src}/comm/src/convert.cpp ${src}/comm/src/validation.cpp
                             ${src}/comm/src/cell_mask.cpp ${src}/comm/src/wire_bytes.cpp
                             ${src}/comm/src/quantization.cpp)
target_include_directories(fuzz_comm PUBLIC ${src}/comm/include ${src}/comm/src)
target_link_libraries(fuzz_comm PUBLIC fuzz_common fuzz_comm_idl CycloneDDS::ddsc)

add_library(fuzz_dataset STATIC ${src}/dataset/src/pcd_io.cpp)
target_include_directories(fuzz_dataset PUBLIC ${src}/dataset/include)
target_link_libraries(fuzz_dataset PUBLIC fuzz_common)

set(fuzz_libs_traci_reply fuzz_sim_bridge)
set(fuzz_libs_dds_sample fuzz_comm)
set(fuzz_libs_pcd_reader fuzz_dataset)
set(fuzz_libs_scenario_manifest fuzz_sim_bridge fuzz_configs)
set(fuzz_libs_net_xml fuzz_sim_bridge)
set(fuzz_libs_poly_xml fuzz_sim_bridge)
foreach(name ${COOPSIM_FUZZ_TARGETS})
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_compile_options(fuzz_${name} PRIVATE ${COOPSIM_WARNINGS})
  target_link_libraries(fuzz_${name} PRIVATE ${fuzz_libs_${name}})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# Writes the DDS target's seed corpus from messages serialized as Cyclone does.
add_executable(fuzz_dds_seeds dds_seeds.cpp)
target_compile_options(fuzz_dds_seeds PRIVATE ${COOPSIM_WARNINGS})
target_link_libraries(fuzz_dds_seeds PRIVATE fuzz_comm)
