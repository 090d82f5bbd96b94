// The soak's memory measurement (issue 19): the process-group sampler on real processes
// (a Python child that grows, one that holds still, both under a shell so the group
// sum matters), the metrics of a known series, a `coopsim bench` cell with `memory:`
// end to end, and bench/soak.yaml itself (the default scenario for an hour).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <set>
#include <thread>

#include "bench_test_util.hpp"
#include "coopsim/jobs/process_memory.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::jobs::testing {
namespace {

using test_support::TempDir;

// `sh -c script` in a process group of its own, its group's RSS sampled every 50 ms
// until it ends.
std::vector<MemorySample> sample_group(const std::string& script) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::execlp("sh", "sh", "-c", script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  ::setpgid(pid, pid);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<MemorySample> samples;
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (const auto kb = process_group_rss_kb(pid); kb > 0) samples.push_back({t, kb});
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(-pid, SIGKILL);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << script;
  return samples;
}

// The shell waits for python (a second process of the group): the sum holds both.
constexpr const char* kGrowing =
    "python3 -c 'import time\n"
    "a = []\n"
    "for _ in range(12):\n"
    "    a.append(bytearray(20 << 20)); time.sleep(0.15)\n"
    "time.sleep(0.2)'; true";
constexpr const char* kFlat =
    "python3 -c 'import time\n"
    "a = bytearray(150 << 20)\n"
    "time.sleep(3.0)'";

TEST(ProcessMemory, AGrowingProcessGroupIsSeenWithItsChildren) {
  const auto samples = sample_group(kGrowing);
  ASSERT_GE(samples.size(), 20u);
  const nlohmann::json m = memory_metrics(samples, 0.1);
  // 12 x 20 MB touched by python, besides the interpreter and the shell.
  EXPECT_GT(m["rss_peak_mb"].get<double>(), 230.0) << m.dump();
  EXPECT_GT(m["rss_growth"].get<double>(), 1.0) << m.dump();
  EXPECT_GT(m["rss_slope_mb_per_h"].get<double>(), 0.0) << m.dump();
}

TEST(ProcessMemory, AProcessThatHoldsItsMemoryDoesNotGrow) {
  const auto samples = sample_group(kFlat);
  ASSERT_GE(samples.size(), 20u);
  // Half the time as warm-up: the interpreter's start and the allocation are well over.
  const nlohmann::json m = memory_metrics(samples, 0.5);
  EXPECT_GT(m["rss_warm_mb"].get<double>(), 150.0) << m.dump();
  EXPECT_LT(m["rss_growth"].get<double>(), 0.02) << m.dump();
}

TEST(ProcessMemory, MetricsOfAKnownSeries) {
  // 100 MB for the first 10 s (warm-up: 10% of 100 s), then +1 MB every 10 s.
  std::vector<MemorySample> s;
  for (int t = 0; t <= 100; t += 5)
    s.push_back({double(t), 1024 * (t <= 10 ? 100 : 100 + (t - 10) / 10)});
  const nlohmann::json m = memory_metrics(s, 0.1);
  EXPECT_DOUBLE_EQ(m["rss_warm_mb"].get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(m["rss_peak_mb"].get<double>(), 109.0);
  EXPECT_NEAR(m["rss_growth"].get<double>(), 0.09, 1e-12);
  EXPECT_DOUBLE_EQ(m["memory_warmup_s"].get<double>(), 10.0);
  // The least-squares slope of a 0.1 MB/s staircase: about 360 MB per hour.
  EXPECT_NEAR(m["rss_slope_mb_per_h"].get<double>(), 360.0, 40.0);
  EXPECT_EQ(memory_metrics({{0, 1}, {1, 2}}, 0.1).size(), 1u);  // only memory_samples
  // A working set reached in a step during the warm-up and held is no growth; the same
  // step after the warm-up is.
  std::vector<MemorySample> step_in_warmup, step_after;
  for (int t = 0; t <= 100; t += 5) {
    // 100, then 130 at 5 s, 125 at the end of the warm-up (10 s), 130 again after it.
    step_in_warmup.push_back({double(t), 1024 * (t == 0 ? 100 : t == 10 ? 125 : 130)});
    step_after.push_back({double(t), 1024 * (t < 50 ? 100 : 125)});
  }
  EXPECT_DOUBLE_EQ(memory_metrics(step_in_warmup, 0.1)["rss_growth"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(memory_metrics(step_in_warmup, 0.1)["rss_warm_last_mb"].get<double>(), 125.0);
  EXPECT_DOUBLE_EQ(memory_metrics(step_after, 0.1)["rss_growth"].get<double>(), 0.25);
}

// A run cell with `memory:` samples its process group: the metrics are in the store and
// summary.json, the check is in report.md and junit.xml, the series is CSV and SVG. Its
// `cavs: [0]` runs the manifest's CAVs (the convoy), not the first N vehicles to depart.
TEST(BenchSoak, AMemoryCellReportsItsRssAndTheCheck) {
  TempDir t;
  const std::string matrix = t / "soakcell.yaml";
  std::ofstream(matrix) << "name: soakcell\nscenario_root: " << test_support::source_dir()
                        << "/scenarios\nruns:\n  scenarios: [urban_grid]\n  methods: [core]\n"
                        << "  cavs: [0]\n  seeds: [42]\n  steps: 40\n  threads: 1\n"
                        << "  memory: {sample_s: 0.2, warmup_frac: 0.5, max_growth: 5.0}\n";
  const auto r = bench(matrix + " --store " + (t / "s.sqlite") + " --out " + (t / "out"));
  ASSERT_EQ(r.rc, 0) << r.output;
  const auto cells = night_cells(store_json(t / "s.sqlite"), 1);
  ASSERT_EQ(cells.size(), 1u);
  const nlohmann::json& cell = cells.begin()->second;
  const nlohmann::json metrics = cell["metrics"];
  ASSERT_TRUE(metrics.contains("rss_growth")) << metrics.dump();
  EXPECT_GE(metrics["memory_samples"].get<int>(), 10) << metrics.dump();
  // libtorch, the model, the Embree scene and libsumo: far more than 100 MB resident.
  EXPECT_GT(metrics["rss_warm_mb"].get<double>(), 100.0) << metrics.dump();
  EXPECT_LT(metrics["rss_peak_mb"].get<double>(), 4096.0) << metrics.dump();
  const std::string dir = cell["out_dir"].get<std::string>();
  EXPECT_EQ(cell["cell_key"], "run/urban_grid/core/manifest/cavs_manifest/seed42/steps40");
  EXPECT_EQ(test_support::read_bytes(dir + "/rep0.cmd").find("--cavs"), std::string::npos);
  // cav0 departs at step 0, cav1 at 15, cav2 at 30: the convoy, and nobody else.
  std::set<std::string> agents;
  std::ifstream perception(dir + "/rep0/perception.jsonl");
  for (std::string line; std::getline(perception, line);)
    agents.insert(nlohmann::json::parse(line)["agent"].get<std::string>());
  EXPECT_EQ(agents, (std::set<std::string>{"cav0", "cav1", "cav2"}));
  EXPECT_NE(test_support::read_bytes(dir + "/rep0.memory.csv").find("t_s,rss_mb\n"),
            std::string::npos);
  EXPECT_NE(test_support::read_bytes(dir + "/rep0.memory.svg").find("<svg"), std::string::npos);
  const std::string report = test_support::read_bytes(t / "out/report.md");
  EXPECT_NE(report.find("| rss_growth |"), std::string::npos) << report;
  EXPECT_NE(report.find("rep0.memory.svg"), std::string::npos) << report;
  const auto junit = check_junit(t / "out/junit.xml");
  EXPECT_EQ(junit.count("bench.soakcell." + cell["cell_key"].get<std::string>() + "/rss_growth"),
            1u);
}

// A soak that dies (here: its timeout) keeps the memory series up to its end: the CSV
// grows as the samples are taken, not only when the run finishes.
TEST(BenchSoak, AKilledMemoryCellKeepsItsSeriesSoFar) {
  TempDir t;
  const std::string matrix = t / "soakkill.yaml";
  std::ofstream(matrix) << "name: soakkill\nscenario_root: " << test_support::source_dir()
                        << "/scenarios\ntimeout_s: 6\nruns:\n  scenarios: [urban_grid]\n"
                        << "  methods: [core]\n  cavs: [0]\n  seeds: [42]\n  steps: 36000\n"
                        << "  threads: 1\n"
                        << "  memory: {sample_s: 0.2, warmup_frac: 0.1, max_growth: 0.1}\n";
  const auto r = bench(matrix + " --store " + (t / "s.sqlite") + " --out " + (t / "out"));
  EXPECT_NE(r.rc, 0) << r.output;
  const auto cells = night_cells(store_json(t / "s.sqlite"), 1);
  ASSERT_EQ(cells.size(), 1u);
  const nlohmann::json& cell = cells.begin()->second;
  EXPECT_EQ(cell["status"], "failed") << cell.dump();
  EXPECT_NE(cell["error"].get<std::string>().find("timed out"), std::string::npos) << cell.dump();
  const std::string csv =
      test_support::read_bytes(cell["out_dir"].get<std::string>() + "/rep0.memory.csv");
  EXPECT_EQ(csv.rfind("t_s,rss_mb\n", 0), 0u) << csv;
  // ~6 s at one sample per 0.2 s, whatever the machine's load.
  EXPECT_GE(std::count(csv.begin(), csv.end(), '\n'), 10) << csv;
}

TEST(BenchSoak, TheSoakMatrixIsTheDefaultScenarioForAnHour) {
  const BenchMatrix m = load_bench_matrix(test_support::source_dir() + "/bench/soak.yaml");
  ASSERT_EQ(m.runs.size(), 1u);
  const BenchRunGroup& g = m.runs[0];
  EXPECT_EQ(g.steps, 36000);
  EXPECT_TRUE(g.memory.enabled());
  EXPECT_DOUBLE_EQ(g.memory.max_growth, 0.10);
  EXPECT_EQ(g.methods, std::vector<std::string>{"core"});
  ASSERT_EQ(g.scenarios.size(), 1u);
  const auto soak = sim_bridge::load_scenario(g.scenarios[0]);
  const auto main_job =
      sim_bridge::load_scenario(test_support::source_dir() + "/scenarios/urban_grid/scenario.yaml");
  EXPECT_EQ(soak.duration_steps, 36000);
  EXPECT_EQ(soak.cavs.ids, main_job.cavs.ids);
  EXPECT_EQ(soak.connectivity["range_m"].as<double>(),
            main_job.connectivity["range_m"].as<double>());
  // An hour at the matrix's timeout even at a quarter of real time.
  EXPECT_GE(m.timeout_s, 3600.0 / 0.25);
  const auto cells = expand_cells(m);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_TRUE(cells[0].config.contains("memory"));
  EXPECT_EQ(cells[0].cavs, 0);  // the manifest's convoy, as the main job runs it
}

}  // namespace
}  // namespace coopsim::jobs::testing
