// The live server fed by a run, both ways, scores what summary.json scores:
//   - distributed: `coopsim server --domain` listening while `coopsim run
//     --external-agents` and two `coopsim agent` processes run; GET /api/runs/<id>
//     shows the run (scenario, method, seed from the world topic) with AP@0.5/0.7 and
//     the GT count of the bridge's summary.json, exactly;
//   - embedded: `run --db --http` records a run whose stored AP equals its summary and
//     whose dashboard API answers while the run goes.
// Shipped core weights and the full 64-beam lidar (its sparse test override finds no
// vehicle with these weights), so the AP compared is a real, non-trivial number.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <regex>
#include <thread>

#include <httplib.h>

#include "coopsim/server/run_store.hpp"
#include "process_test_util.hpp"
#include "run_test_util.hpp"

namespace coopsim::jobs {
namespace {
using namespace testing;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

const std::string kBin = std::string(COOPSIM_BINARY_DIR) + "/bin/coopsim";
const std::string kWeights = std::string(COOPSIM_SOURCE_DIR) + "/weights/core.pt";

// The port a `coopsim server` / `coopsim run --http` printed into its log.
int wait_port(const std::string& log, const std::string& prefix, int timeout_s = 60) {
  const std::regex re(prefix + R"(http://127\.0\.0\.1:(\d+)/)");
  const auto deadline = Clock::now() + std::chrono::seconds(timeout_s);
  while (Clock::now() < deadline) {
    std::ifstream in(log);
    std::string line;
    std::smatch m;
    while (std::getline(in, line))
      if (std::regex_search(line, m, re)) return std::stoi(m[1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return -1;
}

json get_json(int port, const std::string& path) {
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(10, 0);
  auto res = c.Get(path);
  if (!res || res->status != 200) return json();
  return json::parse(res->body, nullptr, false);
}

void expect_ap_equal(const json& run, const json& summary) {
  ASSERT_TRUE(run.contains("ap70")) << run.dump();
  EXPECT_EQ(run["ap70"].get<double>(), summary["ap70"]["value"].get<double>());
  EXPECT_EQ(run["ap50"].get<double>(), summary["ap50"]["value"].get<double>());
  EXPECT_EQ(run["num_gt"].get<int>(), summary["ap70"]["num_gt"].get<int>());
  EXPECT_EQ(run["cav_steps"].get<int>(), summary["frames_scored"].get<int>());
  // Not a trivial equality: GT was there, the model found some of it, not all of it.
  EXPECT_GT(summary["ap70"]["num_gt"].get<int>(), 10);
  EXPECT_GT(summary["ap50"]["tp"].get<int>(), 0);
  EXPECT_GT(summary["ap70"]["value"].get<double>(), 0.0);
}

TEST(RunLiveServer, ServerOnTheDomainScoresADistributedRunLikeItsSummary) {
  if (::access(kBin.c_str(), X_OK) != 0) GTEST_SKIP() << "coopsim binary not built: " << kBin;
  const std::string dir = fresh_dir("live_dist");
  const std::string manifest = pair_manifest(dir);
  const std::string domain = "220", tag = "coopsim-jobs-tests-live-dist";
  const pid_t server =
      spawn({kBin, "server", "--http", "127.0.0.1:0", "--db", dir + "/runs.db", "--domain", domain,
             "--domain-tag", tag, "--run-idle-s", scaled(2), "--step-deadline-ms", scaled(3000)},
            dir + "/server.log");
  const int port = wait_port(dir + "/server.log", "coopsim server: ");
  ASSERT_GT(port, 0) << "the server did not print its address";

  const std::vector<std::string> common = {"--lidar",   "hdl64", "--threads",    "1",
                                           "--domain",  domain,  "--domain-tag", tag,
                                           "--weights", kWeights};
  std::vector<pid_t> agents;
  for (const std::string cav : {"cav0", "fill11"}) {
    std::vector<std::string> a = agent_args(kBin, manifest, cav, 26, dir + "/" + cav, 30);
    a.insert(a.end(), common.begin(), common.end());
    agents.push_back(spawn(a, dir + "/" + cav + ".log"));
  }
  // The bridge waits for 3 world subscribers: both agents and the server, so nobody
  // misses the first steps.
  std::vector<std::string> b = {kBin, "run", manifest, "--external-agents"};
  {
    const auto tail = bridge_args(3, 26, dir + "/bridge", 2000);
    b.insert(b.end(), tail.begin(), tail.end());
  }
  b.insert(b.end(), common.begin(), common.end());
  EXPECT_EQ(wait_code(spawn(b, dir + "/bridge.log")), 0);
  for (pid_t p : agents) EXPECT_EQ(wait_code(p), 0);
  const json summary = read_json(dir + "/bridge/summary.json");

  // The run is finished once no world came for --run-idle-s.
  json runs;
  const auto deadline = Clock::now() + std::chrono::seconds(30 * time_scale());
  while (Clock::now() < deadline) {
    runs = get_json(port, "/api/runs");
    if (runs.is_object() && runs["runs"].size() == 1 && runs["runs"][0]["status"] == "done") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  ASSERT_TRUE(runs.is_object()) << "GET /api/runs failed";
  ASSERT_EQ(runs["runs"].size(), 1u) << runs.dump();
  const int id = runs["runs"][0]["id"].get<int>();
  const json run = get_json(port, "/api/runs/" + std::to_string(id));
  EXPECT_EQ(run["status"], "done");
  EXPECT_EQ(run["scenario"], "urban_grid_pair");
  EXPECT_EQ(run["method"], "core");
  EXPECT_EQ(run["config"]["seed"], summary["seed"]);
  EXPECT_EQ(run["steps"].get<int>(), summary["steps"].get<int>());
  expect_ap_equal(run, summary);

  ::kill(server, SIGTERM);
  EXPECT_EQ(wait_code(server), 0);
}

TEST(RunLiveServer, EmbeddedRunWithDbServesWhileRunningAndStoresItsSummaryAp) {
  if (::access(kBin.c_str(), X_OK) != 0) GTEST_SKIP() << "coopsim binary not built: " << kBin;
  const std::string dir = fresh_dir("live_embedded");
  const std::string manifest = pair_manifest(dir), db = dir + "/runs.db";
  const pid_t run = spawn({kBin,
                           "run",
                           manifest,
                           "--steps",
                           "26",
                           "--out",
                           dir + "/run",
                           "--lidar",
                           "hdl64",
                           "--threads",
                           "2",
                           "--domain",
                           "221",
                           "--domain-tag",
                           "coopsim-jobs-tests-live-embedded",
                           "--weights",
                           kWeights,
                           "--png-frames",
                           "0",
                           "--no-progress",
                           "--db",
                           db,
                           "--http",
                           "127.0.0.1:0"},
                          dir + "/run.log");
  const int port = wait_port(dir + "/run.log", "live dashboard at ");
  ASSERT_GT(port, 0) << "coopsim run did not print its dashboard address";
  // While the run goes, the API shows it live with its steps so far.
  int live_steps = -1;
  const auto deadline = Clock::now() + std::chrono::seconds(120);
  while (Clock::now() < deadline && live_steps <= 0) {
    const json r = get_json(port, "/api/runs/1");
    if (r.is_object() && r.value("live", false)) live_steps = r["steps"].get<int>();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_GT(live_steps, 0) << "the dashboard API never showed the run going";
  EXPECT_LE(live_steps, 26);
  EXPECT_EQ(wait_code(run), 0);
  const json summary = read_json(dir + "/run/summary.json");

  server::RunStore store(db);
  const std::vector<server::RunInfo> runs = store.runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].status, "done");
  EXPECT_EQ(runs[0].steps, summary["steps"].get<int>());
  EXPECT_EQ(runs[0].scenario, "urban_grid_pair");
  EXPECT_EQ(runs[0].method, "core");
  json row = {{"id", runs[0].id}};
  for (const server::BucketMetrics& b : store.buckets(runs[0].id)) {
    if (b.key.dimension != "all") continue;
    row["ap50"] = b.ap50, row["ap70"] = b.ap70, row["num_gt"] = b.num_gt;
    row["cav_steps"] = b.cav_steps;
    // Seg IoU is pooled over frames on both sides.
    EXPECT_DOUBLE_EQ(b.iou_vehicle, summary["seg_iou"]["vehicle"]["iou"].get<double>());
    EXPECT_DOUBLE_EQ(b.iou_road, summary["seg_iou"]["road"]["iou"].get<double>());
  }
  expect_ap_equal(row, summary);
  // The last metrics row carries the same cumulative AP (refreshed every step).
  const auto rows = store.metrics(runs[0].id, 0, 1 << 30);
  ASSERT_EQ(rows.size(), static_cast<size_t>(summary["steps"].get<int>()));
  EXPECT_EQ(rows.back().ap70, summary["ap70"]["value"].get<double>());
}

}  // namespace
}  // namespace coopsim::jobs
