# bench_raycast: rays/s of the full lidar pipeline against a bare rtcIntersect16
# loop over the same rays, vehicle-update cost, and CAV/thread scaling, in one run.
add_executable(bench_raycast bench_raycast.cpp town.cpp)
target_compile_options(bench_raycast PRIVATE ${COOPSIM_WARNINGS})
target_link_libraries(bench_raycast PRIVATE coopsim_raycast TBB::tbb)
