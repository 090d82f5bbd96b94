// Live scoring cost per step, side by side: LiveScorer::ingest() after 100 / 1000 /
// 3000 steps, AP refreshed every step or every 10th (a refresh merges the new
// predictions into each touched bucket's sorted list and walks it: live_ap.hpp), the
// replay of a stored run (resume), and
// the store's one-transaction-per-step append (WAL, synchronous=NORMAL) on a temp file.
// Frames: 7 CAVs, 20 GT boxes and 25 predictions each.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <random>
#include <string>

#include "coopsim/server/live_scorer_runs.hpp"

using namespace coopsim;
using namespace coopsim::server;

namespace {

StepRecord busy_step(std::int64_t step, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-50.0, 50.0), jit(-0.4, 0.4), unit(0.0, 1.0);
  StepRecord r;
  r.step = step;
  r.wall_time_s = 0.05;
  for (int c = 0; c < 7; ++c) {
    CavStep cav;
    cav.cav_id = "cav_" + std::to_string(c);
    for (int i = 0; i < 20; ++i) {
      BevBox b{pos(rng), pos(rng), 0.8, 4.5, 1.8, 1.6, unit(rng) * 3.0, 1.0};
      cav.gt.push_back({b, true});
      b.x_m += jit(rng), b.y_m += jit(rng), b.score = unit(rng);
      cav.boxes.push_back(b);
    }
    for (int i = 0; i < 5; ++i)
      cav.boxes.push_back({pos(rng), pos(rng), 0.8, 4.5, 1.8, 1.6, 0, unit(rng)});
    cav.condition.partners_heard = c % 4;
    cav.condition.mean_partner_distance_m = 10.0 * c;
    cav.sent = {{"cav_0", 20000}, {"cav_1", 24000}};
    cav.timings_ms = {{"encoder", 12.0}, {"fusion", 3.0}};
    r.cavs.push_back(cav);
  }
  return r;
}

void BM_LiveIngestAfterSteps(benchmark::State& state) {
  std::mt19937_64 rng(7);
  LiveScorer scorer(static_cast<int>(state.range(1)));
  std::int64_t step = 0;
  for (; step < state.range(0); ++step) scorer.replay(busy_step(step, rng));
  // The one-time refresh after a replay (resume pays it once) is not the per-step cost.
  scorer.refresh();
  std::vector<StepRecord> next;
  for (int i = 0; i < 64; ++i) next.push_back(busy_step(step + i, rng));
  std::size_t i = 0;
  for (auto _ : state) {
    StepRecord r = next[i % next.size()];
    r.step = step++;
    benchmark::DoNotOptimize(scorer.ingest(r));
    ++i;
  }
  state.SetLabel("steps before: " + std::to_string(state.range(0)) + ", AP every " +
                 std::to_string(state.range(1)) + " steps");
}
BENCHMARK(BM_LiveIngestAfterSteps)
    ->Args({100, 1})
    ->Args({1000, 1})
    ->Args({1000, 10})
    ->Args({3000, 1})
    ->Args({3000, 10})
    ->Unit(benchmark::kMillisecond);

// Resume cost: replaying a stored run of N steps, then one refresh.
void BM_ReplayRun(benchmark::State& state) {
  std::mt19937_64 rng(7);
  std::vector<StepRecord> steps;
  for (int k = 0; k < state.range(0); ++k) steps.push_back(busy_step(k, rng));
  for (auto _ : state) {
    LiveScorer scorer;
    for (const auto& r : steps) scorer.replay(r);
    scorer.refresh();
    benchmark::DoNotOptimize(scorer.touched_buckets());
  }
}
BENCHMARK(BM_ReplayRun)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_StoreAppendStep(benchmark::State& state) {
  char path[] = "/tmp/coopsim_bench_db_XXXXXX";
  const int fd = mkstemp(path);
  close(fd);
  std::remove(path);
  {
    std::mt19937_64 rng(7);
    RunStore store(path);
    LiveScorer scorer;
    const auto id =
        store.create_run(RunInfo{0, "bench", "core", "{}", "", "", "", "", -1, 0, "{}", "", ""});
    std::int64_t step = 0;
    const StepRecord base = busy_step(0, rng);
    for (auto _ : state) {
      StepRecord r = base;
      r.step = step++;
      state.PauseTiming();
      const StepMetrics m = scorer.ingest(r);
      const auto touched = scorer.touched_buckets();
      const std::string totals = run_totals_to_json(scorer.totals());
      state.ResumeTiming();
      store.append_step(id, r, m, touched, totals);
    }
  }
  for (const char* ext : {"", "-wal", "-shm"}) std::remove((std::string(path) + ext).c_str());
}
BENCHMARK(BM_StoreAppendStep)->Unit(benchmark::kMillisecond)->Iterations(300);

}  // namespace
