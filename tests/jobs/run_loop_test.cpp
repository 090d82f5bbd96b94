// The closed loop and the run's robustness: the planner's speeds reach SUMO (closed vs
// open loop differ), a rogue DDS writer's malformed features are dropped and counted
// while the run goes on, a second publisher of a CAV's perception is counted, and SIGINT
// to a `coopsim run` child leaves a valid summary.json
// and the jsonl files, then exits 130.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "coopsim/agent/run_setup.hpp"
#include "coopsim/comm/endpoint.hpp"
#include "coopsim/jobs/run.hpp"
#include "run_test_util.hpp"

namespace coopsim::jobs {
namespace {
using namespace testing;

std::map<std::pair<int, std::string>, double> speeds(const std::string& dir) {
  std::map<std::pair<int, std::string>, double> v;
  for (const auto& p : read_jsonl(dir + "/perception.jsonl"))
    v[{p["step"].get<int>(), p["agent"].get<std::string>()}] = p["speed_mps"].get<double>();
  return v;
}

TEST(RunLoop, ClosedLoopChangesCavSpeedsAgainstOpenLoop) {
  RunConfig closed = small_run("closed", 200, 30);
  RunConfig open = small_run("open", 201, 30);
  open.open_loop = true;
  const auto sc = run_embedded(closed);
  const auto so = run_embedded(open);
  EXPECT_EQ(sc["closed_loop"], true);
  EXPECT_EQ(so["closed_loop"], false);
  const auto vc = speeds(closed.out_dir), vo = speeds(open.out_dir);
  double max_diff = 0.0;
  for (const auto& [key, v] : vc)
    if (auto it = vo.find(key); it != vo.end())
      max_diff = std::max(max_diff, std::abs(v - it->second));
  EXPECT_GT(max_diff, 0.5) << "the planner's commands never reached SUMO";
  // In closed loop SUMO follows the command (within its accel/decel limits): the speed
  // of the next step moves towards what the planner asked for.
  int followed = 0, checked = 0;
  std::map<std::pair<int, std::string>, double> commanded;
  for (const auto& p : read_jsonl(closed.out_dir + "/perception.jsonl"))
    commanded[{p["step"].get<int>(), p["agent"].get<std::string>()}] =
        p["commanded_speed_mps"].get<double>();
  for (const auto& [key, cmd] : commanded) {
    auto next = vc.find({key.first + 1, key.second});
    if (next == vc.end()) continue;
    ++checked;
    followed += std::abs(next->second - cmd) < 0.3 ? 1 : 0;
  }
  ASSERT_GT(checked, 0);
  EXPECT_GE(followed, checked * 8 / 10);
}

TEST(RunLoop, RogueFeatureWriterIsDroppedAndCountedWhileTheRunGoesOn) {
  RunConfig c = small_run("rogue", 202, 24);
  // The rogue joins the run's own DDS scope (an embedded run is otherwise alone on a
  // unique tag that no other participant matches).
  c.domain_tag = "coopsim-jobs-tests-rogue";
  const nlohmann::json s = run_embedded_beside(c, [&](const std::atomic<bool>& done) {
    comm::Participant p(agent::participant_config(c));  // the run's own scope
    comm::Writer<comm::FeatureMsg> w(p);
    int k = 0;
    while (!done.load()) {
      comm::FeatureMsg m;  // malformed: cell mask not 64 x 64 bits, step of the future
      m.sender = k % 2 ? "cav0" : "intruder";
      m.step = 1 + k;
      m.rows = m.cols = 64;
      m.channels = 16;
      m.cell_m = 1.6;
      m.scales.assign(16, 1.0f);
      m.cell_mask.assign(70000 / 8, 0xFF);
      m.values.assign(32, 0);
      w.write(m);
      ++k;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  EXPECT_EQ(s["steps"], 24);
  EXPECT_GT(s["invalid_dropped_total"].get<int>(), 0) << s.dump(1);
  // The honest CAVs still heard each other.
  EXPECT_GT(outcomes(c.out_dir)["delivered"], 0);
}

// A participant on the run's domain that publishes perception as cav0 (valid messages,
// for each step the world topic announces): on a plain domain it cannot be refused, but
// it is no longer silent: each second message for a CAV and step is counted
// (perception_conflicts) and the first kept, so the honest cav0 is scored as before.
TEST(RunLoop, SecondPublisherOfACavsPerceptionIsCounted) {
  RunConfig c = small_run("impostor", 203, 24);
  c.domain_tag = "coopsim-jobs-tests-impostor";
  std::atomic<int> written{0};
  const nlohmann::json s = run_embedded_beside(c, [&](const std::atomic<bool>& done) {
    comm::Participant p(agent::participant_config(c));  // the run's own scope
    comm::Reader<comm::WorldMsg> worlds(p);
    comm::Writer<comm::PerceptionMsg> w(p);
    std::vector<comm::WorldMsg> got;
    while (!done.load()) {
      got.clear();
      if (worlds.wait(std::chrono::milliseconds(50))) worlds.take_all(got);
      for (const auto& world : got) {
        comm::PerceptionMsg m;
        m.agent = "cav0";
        m.step = world.step;
        m.boxes.push_back({1.0f, 2.0f, 0.0f, 4.5f, 1.9f, 1.6f, 0.0f, 0.99f});  // a forged car
        // Twice: whichever of the honest and the forged message arrives first, one
        // of these two is a second message for (cav0, step).
        w.write(m);
        w.write(m);
        written += 2;
      }
    }
  });
  EXPECT_EQ(s["steps"], 24);
  ASSERT_GT(written.load(), 0) << "the impostor never saw a world: the test proves nothing";
  ASSERT_TRUE(s["perception_conflicts"].contains("cav0")) << s.dump(1);
  EXPECT_GT(s["perception_conflicts"]["cav0"].get<int>(), 0);
  EXPECT_FALSE(s["perception_conflicts"].contains("cav1"));
}

TEST(RunLoop, SigintLeavesAValidSummaryAndJsonl) {
  const std::string bin = std::string(COOPSIM_BINARY_DIR) + "/bin/coopsim";
  if (::access(bin.c_str(), X_OK) != 0) GTEST_SKIP() << "coopsim binary not built: " << bin;
  const std::string dir = fresh_dir("sigint");
  const std::vector<std::string> args = {bin,
                                         "run",
                                         urban_grid(),
                                         "--cavs",
                                         "2",
                                         "--steps",
                                         "500",
                                         "--lidar",
                                         "vlp32",
                                         "--azimuth-steps",
                                         "180",
                                         "--domain",
                                         "203",
                                         "--domain-tag",
                                         "coopsim-jobs-tests-sigint",
                                         "--out",
                                         dir,
                                         "--png-frames",
                                         "0"};
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen((dir + "/stdout.txt").c_str(), "w", stdout);
    ::dup2(1, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (read_jsonl(dir + "/timings.jsonl").size() < 4 &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);  // interrupted, after writing everything below
  const auto s = read_json(dir + "/summary.json");
  EXPECT_EQ(s["interrupted"], true);
  const int steps = s["steps"].get<int>();
  EXPECT_GT(steps, 0);
  EXPECT_LT(steps, 500);
  EXPECT_EQ(read_jsonl(dir + "/connectivity.jsonl").size(), static_cast<size_t>(steps));
  EXPECT_EQ(read_jsonl(dir + "/perception.jsonl").size(),
            read_jsonl(dir + "/timings.jsonl").size());
}

}  // namespace
}  // namespace coopsim::jobs
