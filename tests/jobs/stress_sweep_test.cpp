// `coopsim stress` end to end: the real binary spawning real `coopsim-torch run` /
// `bridge` / `agent` processes, real SUMO (city_500_stress) and Cyclone DDS on
// loopback. A small sweep must score every CAV-step and fill stress.json's figures from
// what the processes did; 16 agent processes on one host, discovering each other by
// unicast (the participant-index range Cyclone limits to 10 by default), must finish.
// Small lidar (vlp32, 180 rays per beam) and few steps keep both under a minute.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "coopsim/test_support/files.hpp"
#include "coopsim/test_support/paths.hpp"
#include "coopsim/test_support/process.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::jobs {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string stress_scenario() {
  return test_support::scenario_manifest("city_500_stress");
}

std::string small_lidar() {
  return " --lidar vlp32 --azimuth-steps 180 --no-progress";
}

// Every CAV-step of the count scored, every process exited 0, and the figures measured.
void expect_count_whole(const json& c, int cavs, int steps, size_t processes) {
  SCOPED_TRACE("count " + std::to_string(cavs));
  EXPECT_TRUE(c.value("ok", false)) << c.dump(2);
  EXPECT_FALSE(c.contains("error")) << c.value("error", std::string());
  EXPECT_EQ(c["cav_steps"]["expected"], cavs * steps);
  EXPECT_EQ(c["cav_steps"]["scored"], cavs * steps);
  EXPECT_EQ(c["cav_steps"]["unscored"], 0);
  EXPECT_EQ(c["agents_not_ready"], 0);
  EXPECT_EQ(c["partner_msgs_not_arrived"], 0);
  ASSERT_EQ(c["processes"].size(), processes);
  for (const json& p : c["processes"]) {
    EXPECT_EQ(p["exit_code"], 0) << p["role"] << ": " << test_support::read_bytes(p["log"]);
    EXPECT_GT(p["cpu_total_s"].get<double>(), p["cpu_window_s"].get<double>()) << p["role"];
    EXPECT_GT(p["peak_rss_mb"].get<double>(), 50.0) << p["role"];  // libtorch alone is more
  }
  EXPECT_GT(c["cpu_window_s"].get<double>(), 0.0);
  EXPECT_GT(c["cpu_ms_per_agent_step"].get<double>(), 1.0);
  EXPECT_GT(c["real_time_factor"].get<double>(), 0.0);
  for (const char* s : {"encode_ms", "heads_ms", "raycast_ms", "compress_ms"})
    EXPECT_GT(c["stage_ms_per_agent_step"].value(s, 0.0), 0.0) << s;
  EXPECT_GT(c["bytes_per_message_mean"].get<double>(), 1000.0);
}

TEST(StressSweep, SmallSweepScoresEveryCavStepAndMeasuresEachRun) {
  const std::string dir = test_support::fresh_dir("jobs", "stress_sweep");
  const auto r = test_support::run_coopsim("stress " + stress_scenario() +
                                           " --cavs 1,2 --steps 4 --warmup-steps 1 --domain 224"
                                           " --out " +
                                           dir + small_lidar());
  ASSERT_EQ(r.rc, 0) << r.output;
  const json s = test_support::read_json(dir + "/stress.json");
  ASSERT_EQ(s["counts"].size(), 2u);
  expect_count_whole(s["counts"][0], 1, 4, 1);
  expect_count_whole(s["counts"][1], 2, 4, 1);
  // cav0 and cav1 start 60 m apart: each hears the other every step, and the DDS
  // arrival latency of those samples (not of its own) is noted: 1 per agent-step.
  const json& two = s["counts"][1];
  EXPECT_EQ(two["dds_latency_ms"]["samples"], 2 * 3);  // the 3 steps after the warm-up
  EXPECT_GT(two["partners_used_mean"].get<double>(), 0.5);
  EXPECT_EQ(s["counts"][0]["dds_latency_ms"]["samples"], 0);  // alone: nobody to hear
  EXPECT_TRUE(s["knee"].contains("rule"));
  for (const char* f : {"stress.md", "cost_per_agent_step.svg", "cost_per_agent_step.png"})
    EXPECT_GT(fs::file_size(dir + "/" + f), 100u) << f;
  EXPECT_NE(r.output.find("| 2 | 1 |"), std::string::npos) << r.output;  // the table
}

TEST(StressSweep, SixteenAgentProcessesOnOneHostFinish) {
  const std::string dir = test_support::fresh_dir("jobs", "stress_16_processes");
  const auto r = test_support::run_coopsim(
      "stress " + stress_scenario() +
      " --cavs 16 --agent-processes 16 --steps 3 --warmup-steps 1 --domain 225"
      " --dds-peers 127.0.0.1 --run-timeout-s 240 --out " +
      dir + small_lidar());
  ASSERT_EQ(r.rc, 0) << r.output;
  const json s = test_support::read_json(dir + "/stress.json");
  ASSERT_EQ(s["counts"].size(), 1u);
  const json& c = s["counts"][0];
  EXPECT_EQ(c["agent_processes"], 16);
  expect_count_whole(c, 16, 3, 17);                              // 16 agents and the bridge
  EXPECT_GT(c["dds_latency_ms"]["samples"].get<int>(), 16 * 3);  // between processes
}

}  // namespace
}  // namespace coopsim::jobs
