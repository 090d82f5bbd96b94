// A SUMO child that stops answering (SIGSTOP after a few steps) under the socket
// transport: the step times out naming the address and the command and the child is
// killed and reaped; a stop flag (what SIGTERM sets) ends the wait at once. End to end,
// `coopsim bridge` then exits 1 with the error in its summary within the timeout plus a
// margin, or 143 within 2 s of SIGTERM. Before, the step's recv() blocked forever and
// SIGTERM was ignored (recv restarted after EINTR). Needs the real `sumo`.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <thread>

#include "bridge_cli_util.hpp"
#include "bridge_test_util.hpp"
#include "coopsim/sim_bridge/traci_error.hpp"

namespace coopsim::sim_bridge {
namespace {

using namespace testing;  // bridge_cli_util.hpp
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool reaped(int pid) {
  return ::kill(pid, 0) != 0 && errno == ESRCH;
}

TEST(StuckSumo, StepTimesOutNamingTheCommandAndKillsTheChild) {
  SimBridgeOptions opts = socket_options();
  opts.sumo_timeout_s = 1.0;
  opts.log_path = ::testing::TempDir() + "stuck_sumo_timeout.log";
  SimBridge bridge(load_scenario(scenario_path("pose.sumocfg")), opts);
  for (int i = 0; i < 10; ++i) bridge.step();
  const int pid = bridge.sumo_pid();
  ASSERT_EQ(::kill(pid, SIGSTOP), 0);
  const auto t0 = Clock::now();
  const std::string msg = message_of([&] { bridge.step(); });
  const double took = seconds_since(t0);
  EXPECT_NE(msg.find("TraCI failed at step 11"), std::string::npos) << msg;
  EXPECT_NE(msg.find(" did not answer command 0x02 (simulationStep) within 1 s"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("SUMO at 127.0.0.1:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sumo (pid " + std::to_string(pid) + ", stopped) killed"), std::string::npos)
      << msg;
  EXPECT_GE(took, 1.0);
  EXPECT_LT(took, 2.5);
  EXPECT_TRUE(reaped(pid)) << "the stuck child is killed and reaped with the error";
  const auto t1 = Clock::now();
  bridge.close();
  EXPECT_LT(seconds_since(t1), 0.5) << "close must not wait on the dead connection again";
}

TEST(StuckSumo, StopFlagEndsAStuckStepAtOnce) {
  std::atomic<bool> stop{false};
  SimBridgeOptions opts = socket_options();
  opts.stop = &stop;  // the default 30 s timeout: only the flag can end the wait early
  opts.log_path = ::testing::TempDir() + "stuck_sumo_stop.log";
  SimBridge bridge(load_scenario(scenario_path("pose.sumocfg")), opts);
  for (int i = 0; i < 10; ++i) bridge.step();
  const int pid = bridge.sumo_pid();
  ASSERT_EQ(::kill(pid, SIGSTOP), 0);
  std::thread signal([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop.store(true);
  });
  const auto t0 = Clock::now();
  EXPECT_THROW(bridge.step(), Interrupted);
  EXPECT_LT(seconds_since(t0), 0.3 + 0.25 + 0.7);
  signal.join();
  const auto t1 = Clock::now();
  bridge.close();
  EXPECT_LT(seconds_since(t1), 0.5);
  EXPECT_TRUE(reaped(pid)) << "a child that never heard close is killed at once";
}

class StuckSumoCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kCoopsim))
      GTEST_SKIP() << kCoopsim << " not built (cmake --build --target coopsim)";
    dir_ = fs::path(::testing::TempDir()) /
           ("stuck_sumo_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string out(const std::string& name) const { return (dir_ / name).string(); }

  // `coopsim bridge` over the socket, stepping; returns its SUMO child, then stopped.
  pid_t start_and_stop_sumo(const Child& c) {
    const pid_t sumo = sumo_child_of(c.pid);
    EXPECT_GT(sumo, 0);
    EXPECT_TRUE(grows_past(out("t.csv"), 1000, 30.0)) << "the run never started stepping";
    if (sumo > 0) ::kill(sumo, SIGSTOP);
    return sumo;
  }
  std::vector<std::string> args(const std::vector<std::string>& extra) const {
    std::vector<std::string> a = {"bridge",
                                  scenario_path("pose.sumocfg"),
                                  "--steps",
                                  "100000000",
                                  "--out",
                                  out("run"),
                                  "--trace",
                                  out("t.csv"),
                                  "--sumo-transport",
                                  "socket"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  fs::path dir_;
};

TEST_F(StuckSumoCli, TimeoutEndsTheRunWithTheErrorInItsSummary) {
  const Child c = spawn(args({"--sumo-timeout-s", "2"}), out("stdout.txt"));
  const pid_t sumo = start_and_stop_sumo(c);
  ASSERT_GT(sumo, 0);
  const auto t0 = Clock::now();
  EXPECT_EQ(wait_exit_code(c.pid), 1);
  EXPECT_LT(seconds_since(t0), 2.0 + 3.0) << "the timeout plus a margin for the summary";
  const std::string output = slurp(c.output_path);
  EXPECT_NE(output.find("did not answer command 0x02 (simulationStep) within 2 s"),
            std::string::npos)
      << output;
  const auto s = nlohmann::json::parse(slurp(out("run/summary.json")));
  EXPECT_GT(s["steps"].get<int>(), 0);
  EXPECT_EQ(s["interrupted"], false);
  EXPECT_NE(s.value("error", "").find("within 2 s"), std::string::npos) << s.dump(1);
  EXPECT_GT(fs::file_size(out("t.csv")), 1000u) << "the trace written so far is kept";
  EXPECT_TRUE(becomes_dead(sumo, 1.0)) << "the stopped child is killed";
}

TEST_F(StuckSumoCli, SigtermEndsARunBlockedOnSumoWithin2s) {
  const Child c = spawn(args({}), out("stdout.txt"));  // default timeout, 30 s
  const pid_t sumo = start_and_stop_sumo(c);
  ASSERT_GT(sumo, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // now blocked on the step
  const auto t0 = Clock::now();
  ::kill(c.pid, SIGTERM);
  EXPECT_EQ(wait_exit_code(c.pid), 128 + SIGTERM) << slurp(c.output_path);
  EXPECT_LT(seconds_since(t0), 2.0);
  const auto s = nlohmann::json::parse(slurp(out("run/summary.json")));
  EXPECT_EQ(s["interrupted"], true);
  EXPECT_FALSE(s.contains("error")) << s.dump(1);
  EXPECT_TRUE(becomes_dead(sumo, 1.0));
}

TEST_F(StuckSumoCli, TimeoutOptionIsValidated) {
  const Child c = spawn(args({"--sumo-timeout-s", "0"}), out("stdout.txt"));
  EXPECT_EQ(wait_exit_code(c.pid), 2);
  EXPECT_NE(slurp(c.output_path).find("--sumo-timeout-s: must be in (0, 86400] seconds"),
            std::string::npos)
      << slurp(c.output_path);
}

// Before: with the default libsumo transport the option was accepted and ignored (the
// run went on, exit 0): a user believed a stuck step would end in 2 s. Now refused.
TEST_F(StuckSumoCli, TimeoutWithLibsumoIsRefused) {
  const Child c = spawn({"bridge", scenario_path("pose.sumocfg"), "--steps", "5", "--out",
                         out("run"), "--sumo-timeout-s", "2"},
                        out("stdout.txt"));
  EXPECT_EQ(wait_exit_code(c.pid), 2) << slurp(c.output_path);
  EXPECT_NE(slurp(c.output_path)
                .find("coopsim: usage: --sumo-timeout-s: needs --sumo-transport socket: libsumo "
                      "runs SUMO's step in this process"),
            std::string::npos)
      << slurp(c.output_path);
}

}  // namespace
}  // namespace coopsim::sim_bridge
