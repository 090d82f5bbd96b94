# Lidar ray casting with Embree: static scene + per-step vehicle instances, lidar
# models with noise and BEV pictures. Must not know SUMO, torch, DDS or PCL.
coopsim_add_component(NAME raycast
  PUBLIC_DEPS coopsim_common
  PRIVATE_DEPS embree TBB::tbb)
# The caster's portable, AVX2 and AVX-512 passes must give the same bits: no variant
# may fuse a multiply and an add that another keeps apart (GCC contracts by default).
set_source_files_properties(src/lidar_caster.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
