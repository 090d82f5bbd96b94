// `coopsim bench bench/smoke.yaml` end to end: every cell a real child process, the
// store a real SQLite file, junit.xml checked as CI reads it, report and summary
// written; a bad matrix is refused naming the file and the key.
#include <gtest/gtest.h>

#include <filesystem>

#include "bench_test_util.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::jobs::testing {
namespace {

using test_support::TempDir;

TEST(BenchSmoke, SmokeMatrixEndToEnd) {
  TempDir t;
  const std::string matrix = test_support::source_dir() + "/bench/smoke.yaml";
  const auto r =
      bench(matrix + " --store " + (t / "s.sqlite") + " --out " + (t / "out") + " --jobs 2");
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("0 regressions against no baseline"), std::string::npos) << r.output;

  const auto store = store_json(t / "s.sqlite");
  ASSERT_EQ(store["nights"].size(), 1u);
  const auto& night = store["nights"][0];
  EXPECT_EQ(night["matrix"], "smoke");
  EXPECT_EQ(night["status"], "done");
  EXPECT_EQ(night["shard"], "");
  EXPECT_EQ(night["git_commit"].get<std::string>().size() >= 40 || night["git_commit"] == "unknown",
            true);
  EXPECT_EQ(night["machine_fingerprint"].get<std::string>().size(), 16u);
  EXPECT_TRUE(nlohmann::json::parse(night["machine_json"].get<std::string>()).contains("cores"));
  const auto cells = night_cells(store, night["id"].get<std::int64_t>());
  ASSERT_EQ(cells.size(), 6u);  // 2 methods x 2 profiles + 2 components
  for (const auto& [key, c] : cells) {
    EXPECT_EQ(c["status"], "done") << key << ": " << c["error"];
    EXPECT_EQ(c["config_hash"].get<std::string>().size(), 16u);
    if (c["kind"] == "run") {
      for (const char* m :
           {"ap50", "ap70", "seg_iou_road", "bytes_per_message_mean", "collisions", "hard_brakes",
            "real_time_factor", "mean_step_ms", "cpu_ms_per_step", "agent_encode_ms"})
        EXPECT_TRUE(c["metrics"].contains(m)) << key << " lacks " << m;
      EXPECT_GT(c["metrics"]["ap50"].get<double>(), 0.3) << key;
    }
  }
  // The component cells are ratios with their repetitions.
  const auto& comm = cells.at("component/comm_latency")["metrics"];
  EXPECT_GT(comm["comm_over_ddsperf_median"].get<double>(), 0.0);
  EXPECT_EQ(comm["comm_over_ddsperf_median_reps"].size(), 2u);
  EXPECT_GT(cells.at("component/core_model")["metrics"]["model_cpu_ms_per_agent"].get<double>(), 0);
  // Lossy connectivity is the cell's own: the run got --loss / --latency.
  EXPECT_NE(test_support::read_bytes(
                t / "out/cells/run/urban_grid/core/lossy/cavs3/seed42/steps25/rep0.cmd")
                .find("--loss 0.3 --latency 1"),
            std::string::npos);

  const auto cases = check_junit(t / "out/junit.xml");
  EXPECT_EQ(cases.count("bench.smoke.run/urban_grid/core/ideal/cavs3/seed42/steps25/ap50"), 1u);
  EXPECT_EQ(cases.count("bench.smoke.component/raycast/completed"), 0u);  // not in smoke
  for (const auto& [name, message] : cases) EXPECT_EQ(message, "") << name;
  const auto summary = test_support::read_json(t / "out/summary.json");
  EXPECT_EQ(summary["regressions"].size(), 0u);
  EXPECT_EQ(summary["cells"].size(), 6u);
  const std::string report = test_support::read_bytes(t / "out/report.md");
  EXPECT_NE(report.find("## run/urban_grid/late/lossy"), std::string::npos);
  // The trends over nights (one night so far) are drawn and linked.
  EXPECT_NE(report.find("## Trends over nights"), std::string::npos);
  ASSERT_FALSE(summary["trend_plots"].empty());
  for (const auto& p : summary["trend_plots"])
    EXPECT_NE(test_support::read_bytes(t / ("out/" + p.get<std::string>())).find("<svg"),
              std::string::npos)
        << p;
}

// Each bad matrix exits 2 with one line naming the file and the dotted key.
TEST(BenchSmoke, BadMatrixNamesFileAndKey) {
  TempDir t;
  const std::string base = "name: bad\nscenario_root: " + test_support::source_dir() +
                           "/scenarios\nruns:\n  scenarios: [urban_grid]\n  cavs: [3]\n"
                           "  seeds: [42]\n";
  const struct {
    std::string body, key, what;
  } cases[] = {
      {base + "  methods: [cor]\n", "runs.methods", "unknown method 'cor'"},
      {base + "  methods: [core]\n  connectivity:\n    lossy: {loss: 1.5}\n",
       "runs.connectivity.lossy.loss", "outside [0, 1]"},
      {base + "  methods: [core]\n  stepz: 10\n", "runs.stepz", "unknown key"},
      {base + "  methods: [core]\n  steps: many\n", "runs.steps", "cannot read value 'many'"},
      {base + "  methods: [core]\n  connectivity:\n    o: {outages: [{cav: x, begin_step: 5, "
              "end_step: 2}]}\n",
       "runs.connectivity.o.outages.0.end_step", "begin_step < end_step"},
      {"name: bad\nruns:\n  scenarios: [no_such_place]\n  methods: [core]\n  cavs: [1]\n"
       "  seeds: [1]\n",
       "runs.scenarios", "no_such_place"},
      {base + "  methods: [core]\n  memory: {warmup_frac: 0.1}\n", "runs.memory.sample_s",
       "required"},
      {base + "  methods: [core]\n  memory: {sample_s: 5, max_growth: -1}\n",
       "runs.memory.max_growth", "outside"},
      {"name: bad\ncomponents:\n  gpu_magic: {}\n", "components.gpu_magic", "unknown component"},
      {"name: bad\n", "runs", "no runs and no components"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const std::string path = t / ("bad" + std::to_string(i++) + ".yaml");
    std::ofstream(path) << c.body;
    try {
      load_bench_matrix(path);
      ADD_FAILURE() << "accepted:\n" << c.body;
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path + ": " + c.key), std::string::npos) << what;
      EXPECT_NE(what.find(c.what), std::string::npos) << what;
    }
  }
  // The command: exit 2, the one line naming file and key, nothing stored.
  const std::string bad = t / "bad0.yaml";
  const auto r = bench(bad + " --store " + (t / "s.sqlite") + " --out " + (t / "out"));
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("coopsim: usage: " + bad + ": runs.methods: unknown method 'cor'"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(t / "s.sqlite"));
  const auto shard = bench(test_support::source_dir() + "/bench/smoke.yaml --shard 3/2 --store " +
                           (t / "s.sqlite"));
  EXPECT_EQ(shard.rc, 2) << shard.output;
  EXPECT_NE(shard.output.find("--shard"), std::string::npos) << shard.output;
  const auto inject =
      bench(test_support::source_dir() + "/bench/smoke.yaml --store " + (t / "s.sqlite"),
            "COOPSIM_BENCH_INJECT=faster:2");
  EXPECT_EQ(inject.rc, 2) << inject.output;
  EXPECT_NE(inject.output.find("COOPSIM_BENCH_INJECT"), std::string::npos) << inject.output;
}

// A component program that is not there and a run past its timeout are failed cells
// with their causes (the run's child and its process group killed), not a crash.
TEST(BenchSmoke, MissingProgramAndTimeoutAreFailedCells) {
  TempDir t;
  const std::string matrix =
      write_matrix(t.str(), "broken", 1, 25,
                   "timeout_s: 1.5\nbin_dir: " + (t / "no_bin") + "\ncomponents:\n  raycast: {}\n");
  const auto r = bench(matrix + " --store " + (t / "s.sqlite") + " --out " + (t / "out"));
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("0 regression(s), 2 failed cell(s)"), std::string::npos) << r.output;
  const auto cells = night_cells(store_json(t / "s.sqlite"), 1);
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells.at("component/raycast")["status"], "failed");
  EXPECT_NE(cells.at("component/raycast")["error"].get<std::string>().find(
                "component program " + (t / "no_bin") + "/bench_raycast not found"),
            std::string::npos)
      << cells.at("component/raycast")["error"];
  const auto& run = cells.at("run/urban_grid/core/manifest/cavs3/seed42/steps25");
  EXPECT_EQ(run["status"], "failed");
  EXPECT_NE(run["error"].get<std::string>().find("timed out after 1.5 s"), std::string::npos)
      << run["error"];
  EXPECT_EQ(store_json(t / "s.sqlite")["nights"][0]["status"], "failed");
  const auto junit = check_junit(t / "out/junit.xml");
  EXPECT_NE(junit.at("bench.broken.component/raycast/completed").find("error: component program"),
            std::string::npos);
}

}  // namespace
}  // namespace coopsim::jobs::testing
