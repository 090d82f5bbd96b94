// Static-world costs that recur every step: the three BEV masks per CAV, "what is
// within 80 m" queries (grid index vs linear scan, side by side), and the one-off load.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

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

// Everything within 80 m of a moving point: the grid index against a linear scan of
// precomputed boxes, on urban_grid (arg 0 = 0) and on synthetic cities of N lanes-like
// 30 x 4 m boxes spread at urban density (arg 0 = N).
struct Boxes {
  std::vector<Bbox> boxes;
  SpatialIndex index{20.0};
  Bbox bounds;
};

const Boxes& boxes(int n) {
  static std::map<int, Boxes> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  Boxes& b = cache[n];
  if (n == 0) {
    const StaticWorld& w = world(0);
    for (const auto& r : w.road) b.boxes.push_back(Bbox::of(r.outline));
    for (const auto& m : w.markings) b.boxes.push_back(Bbox::of(m.line));
    for (const auto& x : w.buildings) b.boxes.push_back(Bbox::of(x.outline));
  } else {
    const double side_m = std::sqrt(n * 400.0);  // ~one item per 20 x 20 m
    for (int i = 0; i < n; ++i) {
      const double x = std::fmod(i * 7.31, side_m), y = std::fmod(i * 13.77, side_m);
      b.boxes.push_back(i % 2 ? Bbox{x, y, x + 30.0, y + 4.0} : Bbox{x, y, x + 4.0, y + 30.0});
    }
  }
  for (size_t i = 0; i < b.boxes.size(); ++i) b.index.insert(static_cast<int>(i), b.boxes[i]);
  std::vector<Vec2> corners;
  for (const auto& x : b.boxes)
    corners.push_back({x.xmin_m, x.ymin_m}), corners.push_back({x.xmax_m, x.ymax_m});
  b.bounds = Bbox::of(corners);
  return b;
}

void BM_Near80m(benchmark::State& state) {
  const Boxes& b = boxes(static_cast<int>(state.range(0)));
  const bool brute = state.range(1) == 1;
  int k = 0;
  size_t found = 0;
  for (auto _ : state) {
    const Vec2 c{b.bounds.xmin_m + std::fmod(k * 37.0, b.bounds.xmax_m - b.bounds.xmin_m),
                 b.bounds.ymin_m + std::fmod(k * 53.0, b.bounds.ymax_m - b.bounds.ymin_m)};
    ++k;
    if (brute) {
      for (const auto& x : b.boxes) found += x.distance_to(c) <= 80.0;
    } else {
      found += b.index.query(c, 80.0).size();
    }
  }
  benchmark::DoNotOptimize(found);
  state.counters["items"] = static_cast<double>(b.boxes.size());
  state.SetLabel(brute ? "linear scan" : "grid index");
}
BENCHMARK(BM_Near80m)->ArgsProduct({{0, 10000, 100000}, {0, 1}})->Unit(benchmark::kMicrosecond);

void BM_LoadUrbanGrid(benchmark::State& state) {
  for (auto _ : state) {
    StaticWorld w = static_world_from_sumocfg(kRoot + "/scenarios/urban_grid/urban_grid.sumocfg");
    benchmark::DoNotOptimize(w.road.data());
  }
}
BENCHMARK(BM_LoadUrbanGrid)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
