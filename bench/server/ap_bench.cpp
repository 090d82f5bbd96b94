// AP scoring cost on a crowded frame: 50 GT boxes, 60 predictions (jittered GT plus
// false positives), 3 thresholds. add_frame does the O(preds x GT) matching; ap()
// sorts all predictions of the split.
#include <benchmark/benchmark.h>

#include <random>

#include "coopsim/server/ap_accumulator.hpp"

using namespace coopsim;
using namespace coopsim::server;

namespace {

struct Frame {
  std::vector<BevBox> preds;
  std::vector<GtBox> gt;
};

Frame crowded_frame(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-50.0, 50.0), jit(-0.3, 0.3), unit(0.0, 1.0);
  Frame f;
  for (int i = 0; i < 50; ++i) {
    BevBox b;
    b.x_m = pos(rng);
    b.y_m = pos(rng);
    b.length_m = 4.5;
    b.width_m = 1.8;
    b.yaw_rad = kPi * unit(rng);
    f.gt.push_back({b, i % 10 != 0});
    b.x_m += jit(rng);
    b.y_m += jit(rng);
    b.score = unit(rng);
    f.preds.push_back(b);
  }
  for (int i = 0; i < 10; ++i) {
    BevBox b;
    b.x_m = pos(rng);
    b.y_m = pos(rng);
    b.length_m = 4.5;
    b.width_m = 1.8;
    b.score = unit(rng);
    f.preds.push_back(b);
  }
  return f;
}

void BM_AddFrame(benchmark::State& state) {
  std::mt19937_64 rng(1);
  const Frame f = crowded_frame(rng);
  DetectionAccumulator acc;
  for (auto _ : state) benchmark::DoNotOptimize(acc.add_frame(f.preds, f.gt));
  state.SetItemsProcessed(state.iterations());  // frames
}

void BM_ApOver1000Frames(benchmark::State& state) {
  const auto sorting = state.range(0) ? ApSorting::kPerFrame : ApSorting::kGlobal;
  std::mt19937_64 rng(2);
  DetectionAccumulator acc;
  for (int i = 0; i < 1000; ++i) {
    const Frame f = crowded_frame(rng);
    acc.add_frame(f.preds, f.gt);
  }
  for (auto _ : state) benchmark::DoNotOptimize(acc.ap(0.5, sorting).value);
  state.SetLabel(sorting == ApSorting::kGlobal ? "global" : "per_frame");
}

}  // namespace

BENCHMARK(BM_AddFrame)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ApOver1000Frames)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
