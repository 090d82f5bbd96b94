// bench_world_load's coopsim side: one load of a scenario's world the way a run does it
// (net + polygon files from the .sumocfg, then the Embree static scene), timed by
// phase. world_load_bench.sh runs it next to `sumo` loading the same net.
//   usage: bench_world_load_coopsim <scenario.sumocfg>
#include <chrono>
#include <cstdio>
#include <exception>

#include "coopsim/agent/world_scene.hpp"
#include "coopsim/raycast/lidar_scene.hpp"
#include "coopsim/sim_bridge/static_world.hpp"

using namespace coopsim;

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <scenario.sumocfg>\n", argv[0]);
    return 2;
  }
  try {
    const auto t0 = Clock::now();
    const sim_bridge::StaticWorld world = sim_bridge::static_world_from_sumocfg(argv[1]);
    const double world_ms = ms_since(t0);
    const auto t1 = Clock::now();
    const raycast::StaticWorld input = agent::to_scene_input(world);
    const double input_ms = ms_since(t1);
    const auto t2 = Clock::now();
    const raycast::LidarScene scene(input);
    const double scene_ms = ms_since(t2);
    std::printf(
        "coopsim: %zu lanes, %zu buildings, %zu road polygons, %zu markings, %zu triangles\n",
        world.net.lanes.size(), world.buildings.size(), world.road.size(), world.markings.size(),
        scene.stats().triangles);
    std::printf("coopsim: static world %.0f ms, scene input %.0f ms, Embree scene %.0f ms\n",
                world_ms, input_ms, scene_ms);
    std::printf("coopsim: in-process total %.0f ms\n", ms_since(t0));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
