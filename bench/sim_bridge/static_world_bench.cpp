// Static-world costs that recur every step: the three BEV masks per CAV, "what is
// within 80 m" queries (grid index vs brute force, side by side), and the one-off load.
#include <benchmark/benchmark.h>

#include <cmath>

#include "coopsim/sim_bridge/seg_masks.hpp"
#include "coopsim/sim_bridge/static_world.hpp"

using namespace coopsim;
using namespace coopsim::sim_bridge;

namespace {

const std::string kRoot = COOPSIM_SOURCE_DIR;

const StaticWorld& world(int which) {
  static const StaticWorld grid =
      static_world_from_sumocfg(kRoot + "/scenarios/urban_grid/urban_grid.sumocfg");
  static const StaticWorld town = static_world_from_sumocfg(kRoot + "/scenarios/town/town.sumocfg");
  return which == 0 ? grid : town;
}

// 40 car boxes along the lanes near the ego, as a busy step would have.
std::vector<VehicleBox> vehicles_near(const StaticWorld& w, Vec2 c) {
  std::vector<VehicleBox> out;
  for (int i : w.near(c, 50.0).road) {
    const auto& r = w.road[i];
    if (r.kind != SurfaceKind::kLane || out.size() >= 40) continue;
    VehicleBox v;
    v.pose.x_m = 0.5 * (r.outline.front().x + r.outline[r.outline.size() / 2].x);
    v.pose.y_m = 0.5 * (r.outline.front().y + r.outline[r.outline.size() / 2].y);
    v.length_m = 4.5;
    v.width_m = 1.8;
    out.push_back(v);
  }
  return out;
}

void BM_SegMasks(benchmark::State& state) {
  const StaticWorld& w = world(static_cast<int>(state.range(0)));
  const Bbox b = w.bounds();
  Pose ego;
  ego.x_m = 0.5 * (b.xmin_m + b.xmax_m) + 3.0;
  ego.y_m = 0.5 * (b.ymin_m + b.ymax_m) - 2.0;
  ego.yaw_rad = 0.3;
  const auto veh = vehicles_near(w, {ego.x_m, ego.y_m});
  for (auto _ : state) {
    SegMasks m = render_seg_masks(w, ego, veh);
    benchmark::DoNotOptimize(m.road.cells.data());
  }
  state.counters["vehicles"] = static_cast<double>(veh.size());
}
BENCHMARK(BM_SegMasks)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_Near80m(benchmark::State& state) {
  const StaticWorld& w = world(0);
  const bool brute = state.range(0) == 1;
  const Bbox b = w.bounds();
  int k = 0;
  size_t found = 0;
  for (auto _ : state) {
    const Vec2 c{b.xmin_m + std::fmod(k * 37.0, b.xmax_m - b.xmin_m),
                 b.ymin_m + std::fmod(k * 53.0, b.ymax_m - b.ymin_m)};
    ++k;
    if (brute) {
      for (size_t i = 0; i < w.road.size(); ++i)
        found += Bbox::of(w.road[i].outline).distance_to(c) <= 80.0;
      for (size_t i = 0; i < w.buildings.size(); ++i)
        found += Bbox::of(w.buildings[i].outline).distance_to(c) <= 80.0;
      for (size_t i = 0; i < w.markings.size(); ++i)
        found += Bbox::of(w.markings[i].line).distance_to(c) <= 80.0;
    } else {
      const auto n = w.near(c, 80.0);
      found += n.road.size() + n.buildings.size() + n.markings.size();
    }
  }
  benchmark::DoNotOptimize(found);
  state.SetLabel(brute ? "brute force" : "grid index");
}
BENCHMARK(BM_Near80m)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_LoadUrbanGrid(benchmark::State& state) {
  for (auto _ : state) {
    StaticWorld w = static_world_from_sumocfg(kRoot + "/scenarios/urban_grid/urban_grid.sumocfg");
    benchmark::DoNotOptimize(w.road.data());
  }
}
BENCHMARK(BM_LoadUrbanGrid)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
