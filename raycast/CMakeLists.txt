# Lidar ray casting with Embree: static scene + per-step vehicle instances, lidar
# models with noise, PCD I/O and BEV pictures. Must not know SUMO, torch or DDS.
coopsim_add_component(NAME raycast
  PUBLIC_DEPS coopsim_common
  PRIVATE_DEPS embree TBB::tbb ${PCL_LIBRARIES})
# PCL is used by src/pcd_io.cpp only; its include paths stay private.
target_include_directories(coopsim_raycast SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(coopsim_raycast PRIVATE ${PCL_DEFINITIONS})
# The caster's portable, AVX2 and AVX-512 passes must give the same bits: no variant
# may fuse a multiply and an add that another keeps apart (GCC contracts by default).
set_source_files_properties(src/lidar_caster.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
