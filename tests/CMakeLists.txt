# Test suites mirror the source tree: tests/<folder>/ tests <folder>/.
foreach(component common sim_bridge raycast dataset core_model comm server agent apps scenarios)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
