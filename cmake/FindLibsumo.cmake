# FindLibsumo: SUMO's C++ API for running SUMO inside this process (libsumocpp.so and
# /usr/include/libsumo, shipped by Debian's `sumo` package). SUMO has no CMake config.
# Defines Libsumo::libsumocpp.
find_path(Libsumo_INCLUDE_DIR libsumo/libsumo.h)
find_library(Libsumo_LIBRARY sumocpp)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Libsumo REQUIRED_VARS Libsumo_LIBRARY Libsumo_INCLUDE_DIR)
if(Libsumo_FOUND AND NOT TARGET Libsumo::libsumocpp)
  add_library(Libsumo::libsumocpp UNKNOWN IMPORTED)
  set_target_properties(Libsumo::libsumocpp PROPERTIES IMPORTED_LOCATION ${Libsumo_LIBRARY}
                        INTERFACE_INCLUDE_DIRECTORIES ${Libsumo_INCLUDE_DIR})
endif()
