# Benchmarks mirror the source tree: bench/<component>/ measures <component>/.
foreach(component sim_bridge raycast dataset core_model comm server agent apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
