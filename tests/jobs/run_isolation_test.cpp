// Runs are isolated from each other: two embedded runs of the default scenario with the
// same seed, started at the same moment on the same host and the same (default) DDS
// domain, each produce exactly what one run alone produces; the same for two gen-data
// runs. Before each embedded run had its own discovery tag, two such runs heard each
// other's samples of the same step and fused them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "coopsim/test_support/files.hpp"
#include "coopsim/test_support/paths.hpp"
#include "coopsim/test_support/process.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::jobs {
namespace {

namespace ts = test_support;
using nlohmann::json;

// The summary without what legitimately differs between two runs of one seed: wall
// times (and rates derived from them), the run's own DDS tag, and the thread count
// the runs were given (the result must not depend on it).
json without_timings(json s) {
  for (const char* k : {"wall_s", "real_time_factor", "mean_agent_stage_ms", "mean_raycast_all_ms",
                        "mean_step_ms", "mean_step_phase_ms", "threads"})
    s.erase(k);
  s["dds"].erase("tag");
  return s;
}

// `coopsim run` of the default scenario, a comm range wide enough that the CAVs hear
// each other (so that crosstalk would change what they fuse), 40 steps, no pictures.
std::vector<std::string> run_args(const std::string& out, int threads) {
  return {ts::coopsim_binary(),
          "run",
          ts::scenario_manifest(),
          "--steps",
          "40",
          "--seed",
          "5",
          "--comm-range",
          "300",
          "--threads",
          std::to_string(threads),
          "--png-frames",
          "0",
          "--no-progress",
          "--out",
          out};
}

TEST(RunIsolation, TwoRunsStartedTogetherEachEqualTheRunAlone) {
  const std::string root = ts::fresh_dir("jobs", "isolation_run");
  const std::string alone = root + "/alone", a = root + "/a", b = root + "/b";
  // Alone with two threads, together with one each: the result depends on neither.
  ASSERT_EQ(ts::wait_code(ts::spawn(run_args(alone, 2), root + "/alone.log")), 0)
      << ts::read_bytes(root + "/alone.log");
  const pid_t pa = ts::spawn(run_args(a, 1), root + "/a.log");
  const pid_t pb = ts::spawn(run_args(b, 1), root + "/b.log");
  const int ra = ts::wait_code(pa), rb = ts::wait_code(pb);
  ASSERT_EQ(ra, 0) << ts::read_bytes(root + "/a.log");
  ASSERT_EQ(rb, 0) << ts::read_bytes(root + "/b.log");

  const std::string expected = ts::read_bytes(alone + "/perception.jsonl");
  ASSERT_FALSE(expected.empty());
  int with_partner = 0;
  for (const json& line : ts::read_jsonl(alone + "/perception.jsonl"))
    with_partner += line["partners_used"].empty() ? 0 : 1;
  EXPECT_GT(with_partner, 0) << "no CAV-step used a partner: equality would prove little";
  const json summary = without_timings(ts::read_json(alone + "/summary.json"));
  for (const std::string& run : {a, b}) {
    SCOPED_TRACE(run);
    EXPECT_TRUE(ts::read_bytes(run + "/perception.jsonl") == expected);
    EXPECT_EQ(without_timings(ts::read_json(run + "/summary.json")), summary);
    EXPECT_EQ(ts::read_bytes(run + "/connectivity.jsonl"),
              ts::read_bytes(alone + "/connectivity.jsonl"));
  }
  // Each run was on a scope of its own.
  const std::string tag_a = ts::read_json(a + "/summary.json")["dds"]["tag"];
  const std::string tag_b = ts::read_json(b + "/summary.json")["dds"]["tag"];
  EXPECT_NE(tag_a, tag_b);
  EXPECT_FALSE(tag_a.empty());
}

TEST(RunIsolation, TwoGenDataRunsStartedTogetherEachEqualTheRunAlone) {
  const std::string root = ts::fresh_dir("jobs", "isolation_gen_data");
  auto args = [&](const std::string& out) {
    return std::vector<std::string>{ts::coopsim_binary(),
                                    "gen-data",
                                    ts::scenario_manifest(),
                                    "--out",
                                    out,
                                    "--frames",
                                    "4",
                                    "--every",
                                    "10",
                                    "--seed",
                                    "6"};
  };
  ASSERT_EQ(ts::wait_code(ts::spawn(args(root + "/alone"), root + "/alone.log")), 0)
      << ts::read_bytes(root + "/alone.log");
  const pid_t pa = ts::spawn(args(root + "/a"), root + "/a.log");
  const pid_t pb = ts::spawn(args(root + "/b"), root + "/b.log");
  ASSERT_EQ(ts::wait_code(pa), 0) << ts::read_bytes(root + "/a.log");
  ASSERT_EQ(ts::wait_code(pb), 0) << ts::read_bytes(root + "/b.log");
  const auto expected = ts::tree_bytes(root + "/alone");
  ASSERT_GT(expected.size(), 8u);
  for (const char* run : {"/a", "/b"}) {
    const auto got = ts::tree_bytes(root + run);
    ASSERT_EQ(got.size(), expected.size()) << run;
    for (const auto& [path, bytes] : expected) {
      auto it = got.find(path);
      ASSERT_NE(it, got.end()) << run << " lacks " << path;
      EXPECT_TRUE(it->second == bytes) << run << ": " << path << " differs";
    }
  }
}

}  // namespace
}  // namespace coopsim::jobs
