# bench_raycast: rays/s of the full lidar pipeline against a bare rtcIntersect16
# loop over the same rays, vehicle-update cost, and CAV/thread scaling, in one run.
coopsim_add_benchmark(NAME bench_raycast SOURCES bench_raycast.cpp town.cpp
  LIBS coopsim_raycast TBB::tbb)
