// Distributed mode: `coopsim bridge --domain` (bridge + scorer) and one `coopsim agent`
// process per CAV on one DDS domain give the embedded run's results for the same seed;
// killing one agent process mid-run leaves the bridge (here its alias `coopsim run
// --external-agents`) and the other agent running, the dead one reported as not ready.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <thread>

#include "coopsim/jobs/run.hpp"
#include "process_test_util.hpp"

namespace coopsim::jobs {
namespace {
using namespace testing;

const std::string& kBin = coopsim_bin();

std::vector<std::string> common_args(const std::string& domain, const std::string& tag) {
  // The in-process embedded run below uses the seeded random init (RunConfig default),
  // so the agent processes must not pick up the shipped weights.
  return {"--azimuth-steps", "180", "--threads", "1",     "--domain", domain,
          "--domain-tag",    tag,   "--weights", "random"};
}

TEST(RunDistributed, BridgePlusAgentProcessesEqualTheEmbeddedRun) {
  if (::access(kBin.c_str(), X_OK) != 0) GTEST_SKIP() << "coopsim binary not built: " << kBin;
  RunConfig emb = small_run("dist_embedded", 214, 24);
  emb.threads = 1;  // torch threads per agent equal to the agent processes' (1)
  run_embedded(emb);

  const std::string dir = fresh_dir("dist");
  const std::string manifest = pair_manifest(dir);
  const auto common = common_args("215", "coopsim-jobs-tests-dist");
  std::vector<pid_t> agents;
  for (const std::string cav : {"cav0", "fill11"}) {
    std::vector<std::string> a = agent_args(kBin, manifest, cav, 24, dir + "/" + cav, 30);
    a.insert(a.end(), common.begin(), common.end());
    agents.push_back(spawn(a, dir + "/" + cav + ".log"));
  }
  const std::vector<std::string> b = {kBin,
                                      "bridge",
                                      manifest,
                                      "--domain",
                                      "215",
                                      "--domain-tag",
                                      "coopsim-jobs-tests-dist",
                                      "--agent-processes",
                                      "2",
                                      "--steps",
                                      "24",
                                      "--out",
                                      dir + "/bridge",
                                      "--png-frames",
                                      "0",
                                      "--no-progress",
                                      "--azimuth-steps",
                                      "180",
                                      "--ready-timeout-ms",
                                      scaled(2000)};
  EXPECT_EQ(wait_code(spawn(b, dir + "/bridge.log")), 0);
  for (pid_t p : agents) EXPECT_EQ(wait_code(p), 0);

  EXPECT_GT(
      expect_same_perception(emb.out_dir + "/perception.jsonl", dir + "/bridge/perception.jsonl"),
      0)
      << "no step had a partner: the equality proves little";
  // The scorer's summary over those lines: equal too.
  const auto es = read_json(emb.out_dir + "/summary.json");
  const auto ds = read_json(dir + "/bridge/summary.json");
  for (const char* f : {"ap50", "ap70", "seg_iou", "safety", "steps"}) EXPECT_EQ(es[f], ds[f]) << f;
  EXPECT_EQ(ds["external_agents"], true);
}

TEST(RunDistributed, KillingOneAgentProcessLeavesTheRestRunning) {
  if (::access(kBin.c_str(), X_OK) != 0) GTEST_SKIP() << "coopsim binary not built: " << kBin;
  const std::string dir = fresh_dir("dist_kill");
  const std::string manifest = pair_manifest(dir);
  const auto common = common_args("216", "coopsim-jobs-tests-dist-kill");
  std::vector<pid_t> agents;
  for (const std::string cav : {"cav0", "fill11"}) {
    std::vector<std::string> a = agent_args(kBin, manifest, cav, 30, dir + "/" + cav, 5, 200);
    a.insert(a.end(), common.begin(), common.end());
    agents.push_back(spawn(a, dir + "/" + cav + ".log"));
  }
  std::vector<std::string> b = {kBin, "run", manifest, "--external-agents"};
  {
    const auto tail = bridge_args(2, 30, dir + "/bridge", 1500);
    b.insert(b.end(), tail.begin(), tail.end());
  }
  b.insert(b.end(), common.begin(), common.end());
  const pid_t bridge = spawn(b, dir + "/bridge.log");
  // Kill fill11's process once it has worked a few steps with its CAV present.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60 * time_scale());
  while (read_jsonl(dir + "/fill11/perception.jsonl").size() < 3 &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ::kill(agents[1], SIGKILL);
  EXPECT_EQ(wait_code(bridge), 0);
  EXPECT_EQ(wait_code(agents[0]), 0);
  wait_code(agents[1]);

  const auto s = read_json(dir + "/bridge/summary.json");
  EXPECT_EQ(s["steps"], 30);
  EXPECT_GT(s["agents_not_ready"].get<int>(), 0);
  // cav0 answered every step to the end; fill11's last answer is before the end.
  const auto d = by_key(dir + "/bridge/perception.jsonl");
  int cav0 = 0, fill11_last = 0;
  for (const auto& [key, line] : d) {
    if (key.second == "cav0") ++cav0;
    if (key.second == "fill11") fill11_last = std::max(fill11_last, key.first);
  }
  EXPECT_EQ(cav0, 30);
  EXPECT_GT(fill11_last, 0);
  EXPECT_LT(fill11_last, 30);
}

}  // namespace
}  // namespace coopsim::jobs
