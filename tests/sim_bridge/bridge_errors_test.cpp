// Failure paths of SimBridge with the real `sumo`: missing binary, unreadable and
// invalid configs, SUMO killed mid-run; and no orphan SUMO on any of them.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <functional>

#include "bridge_test_util.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/sim_bridge.hpp"
#include "coopsim/sim_bridge/sumo_process.hpp"

namespace coopsim::sim_bridge {
namespace {

bool process_gone(int pid) {
  // Reaped children vanish; ESRCH means no such process any more.
  return ::kill(pid, 0) != 0 && errno == ESRCH;
}

TEST(BridgeErrors, MissingSumoBinaryNamesIt) {
  SimBridgeOptions opts;
  opts.sumo_binary = "/nonexistent/sumo";
  const std::string msg = testing::message_of(
      [&] { SimBridge b(load_scenario(testing::scenario_path("pose.sumocfg")), opts); });
  EXPECT_NE(msg.find("/nonexistent/sumo"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
}

TEST(BridgeErrors, EnvironmentOverridesSumoBinary) {
  ::setenv("COOPSIM_SUMO", "/nonexistent/sumo-from-env", 1);
  EXPECT_EQ(default_sumo_binary(), "/nonexistent/sumo-from-env");
  const std::string msg = testing::message_of([] {
    SimBridge b(load_scenario(testing::scenario_path("pose.sumocfg")), testing::socket_options());
  });
  ::unsetenv("COOPSIM_SUMO");
  EXPECT_NE(msg.find("/nonexistent/sumo-from-env"), std::string::npos) << msg;
  EXPECT_EQ(default_sumo_binary(), "sumo");
}

TEST(BridgeErrors, MissingScenarioFile) {
  const std::string msg = testing::message_of([] { load_scenario("/nonexistent/run.sumocfg"); });
  EXPECT_NE(msg.find("/nonexistent/run.sumocfg"), std::string::npos) << msg;
  ScenarioManifest m;
  m.sumocfg_path = "/nonexistent/other.sumocfg";
  const std::string msg2 = testing::message_of([&] { SimBridge b(m, SimBridgeOptions{}); });
  EXPECT_NE(msg2.find("/nonexistent/other.sumocfg"), std::string::npos) << msg2;
  EXPECT_NE(msg2.find("not readable"), std::string::npos) << msg2;
}

TEST(BridgeErrors, InvalidConfigQuotesSumosLog) {
  SimBridgeOptions opts = testing::socket_options();
  opts.log_path = ::testing::TempDir() + "bad_config_sumo.log";
  const std::string cfg = testing::scenario_path("bad_missing_net.sumocfg");
  const std::string msg = testing::message_of([&] { SimBridge b(load_scenario(cfg), opts); });
  EXPECT_NE(msg.find(cfg), std::string::npos) << msg;                     // names the config
  EXPECT_NE(msg.find("no_such_file.net.xml"), std::string::npos) << msg;  // SUMO's own line
  EXPECT_NE(msg.find("exited with status 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find(opts.log_path), std::string::npos) << msg;
  std::ifstream log(opts.log_path);
  EXPECT_TRUE(log.good()) << "the log stays on disk";
}

TEST(BridgeErrors, SumoKilledMidRunIsReportedWithItsLog) {
  SimBridgeOptions opts = testing::socket_options();
  opts.log_path = ::testing::TempDir() + "killed_sumo.log";
  SimBridge bridge(load_scenario(testing::scenario_path("pose.sumocfg")), opts);
  for (int i = 0; i < 10; ++i) bridge.step();
  const int pid = bridge.sumo_pid();
  ASSERT_GT(pid, 0);
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  const std::string msg = testing::message_of([&] { bridge.step(); });
  EXPECT_NE(msg.find("killed by signal 9"), std::string::npos) << msg;
  EXPECT_NE(msg.find("mid-run at step 11"), std::string::npos) << msg;
  EXPECT_NE(msg.find(opts.log_path), std::string::npos) << msg;
  bridge.close();
  EXPECT_TRUE(process_gone(pid));
}

TEST(BridgeErrors, NoOrphanAfterDestruction) {
  int pid = -1;
  {
    SimBridge bridge(load_scenario(testing::scenario_path("pose.sumocfg")),
                     testing::socket_options());
    bridge.step();
    pid = bridge.sumo_pid();
    ASSERT_EQ(::kill(pid, 0), 0) << "SUMO runs while the bridge lives";
  }
  EXPECT_TRUE(process_gone(pid));
}

TEST(BridgeErrors, AttachToRunningSumo) {
  // Start SUMO ourselves (as a user would on another host) and attach by address.
  SumoLaunchOptions launch;
  launch.sumo_binary = default_sumo_binary();
  launch.sumocfg_path = testing::scenario_path("pose.sumocfg");
  launch.log_path = ::testing::TempDir() + "attached_sumo.log";
  SumoProcess sumo(launch);
  SimBridgeOptions opts;
  opts.traci_address = "127.0.0.1:" + std::to_string(sumo.port());
  SimBridge bridge(load_scenario(launch.sumocfg_path), opts);
  EXPECT_EQ(bridge.sumo_pid(), -1);
  for (int i = 0; i < 25; ++i) bridge.step();
  EXPECT_NEAR(bridge.world().sim_time_s, 2.5, 1e-9);
  EXPECT_EQ(bridge.world().vehicles.size(), 2u);  // v0 (t=0) and v1 (t=2)
  bridge.close();
  EXPECT_TRUE(sumo.wait_exit(5.0)) << "SUMO ends after the client closes";
  EXPECT_TRUE(sumo.exited_cleanly()) << sumo.exit_description();

  SimBridgeOptions bad;
  bad.traci_address = "127.0.0.1";
  EXPECT_THROW(SimBridge(load_scenario(launch.sumocfg_path), bad), UsageError);
}

}  // namespace
}  // namespace coopsim::sim_bridge
