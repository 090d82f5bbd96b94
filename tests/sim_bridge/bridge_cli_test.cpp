// `coopsim bridge` end to end: summary and trace contents, exit codes, SIGINT (clean
// stop with a summary), SIGKILL of coopsim (SUMO dies with it through PDEATHSIG) and
// SIGKILL of SUMO (exit 1 quoting the log, summary kept). Needs the `coopsim`
// binary next to this test; skipped with the reason when it is not built.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "bridge_cli_util.hpp"
#include "bridge_test_util.hpp"

namespace coopsim::sim_bridge {
namespace {

namespace fs = std::filesystem;
using namespace testing;  // bridge_cli_util.hpp

class BridgeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kCoopsim))
      GTEST_SKIP() << kCoopsim << " not built (cmake --build --target coopsim)";
    dir_ = fs::path(::testing::TempDir()) /
           ("bridge_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string out(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(BridgeCli, SummaryAndTrace) {
  const Child c = spawn({"bridge", testing::scenario_path("pose.yaml"), "--steps", "50", "--out",
                         out("run"), "--trace", out("trace.csv")},
                        out("stdout.txt"));
  ASSERT_EQ(wait_exit_code(c.pid), 0) << slurp(c.output_path);
  const auto s = nlohmann::json::parse(slurp(out("run/summary.json")));
  EXPECT_EQ(s["steps"], 50);
  EXPECT_NEAR(s["sim_time_s"].get<double>(), 5.0, 1e-9);
  EXPECT_EQ(s["vehicles_seen"], 3);  // departures at 0, 2, 4 s
  EXPECT_EQ(s["max_concurrent"], 3);
  EXPECT_EQ(s["cavs"], 1);  // manifest CAVs v1, v3; only v1 departed
  EXPECT_EQ(s["collisions"], 0);
  EXPECT_EQ(s["interrupted"], false);
  EXPECT_GT(s["steps_per_s"].get<double>(), 0.0);
  // Rows: v0 in 50 steps, v1 in 30 (from 2.1 s), v2 in 10 (from 4.1 s), plus the header.
  std::ifstream trace(out("trace.csv"));
  int lines = 0, cav_rows = 0;
  for (std::string line; std::getline(trace, line); ++lines) {
    if (line.size() > 2 && line.substr(line.size() - 2) == ",1") ++cav_rows;
  }
  EXPECT_EQ(lines, 1 + 50 + 30 + 10);
  EXPECT_EQ(cav_rows, 30);
  EXPECT_NE(slurp(c.output_path).find("bridge summary: libsumo, steps 50"), std::string::npos);
}

TEST_F(BridgeCli, JsonTraceAndCavOverride) {
  const Child c = spawn({"bridge", testing::scenario_path("pose.sumocfg"), "--steps", "30",
                         "--cavs", "1", "--out", out("run"), "--trace", out("t.jsonl")},
                        out("stdout.txt"));
  ASSERT_EQ(wait_exit_code(c.pid), 0) << slurp(c.output_path);
  EXPECT_EQ(nlohmann::json::parse(slurp(out("run/summary.json")))["cavs"], 1);
  std::ifstream trace(out("t.jsonl"));
  std::string first;
  std::getline(trace, first);
  const auto row = nlohmann::json::parse(first);
  EXPECT_EQ(row["id"], "v0");
  EXPECT_EQ(row["is_cav"], true);
  EXPECT_EQ(row["lane"], "straight_0");
}

TEST_F(BridgeCli, ExitCodes) {
  Child c = spawn({"bridge", "/nonexistent/x.sumocfg"}, out("a.txt"));
  EXPECT_EQ(wait_exit_code(c.pid), 1);
  EXPECT_NE(slurp(c.output_path).find("/nonexistent/x.sumocfg"), std::string::npos);
  c = spawn({"bridge", testing::scenario_path("pose.sumocfg"), "--steps", "abc"}, out("b.txt"));
  EXPECT_EQ(wait_exit_code(c.pid), 2);
  c = spawn({"bridge", testing::scenario_path("pose.sumocfg"), "--sumo", "/nonexistent/sumo"},
            out("c.txt"));
  EXPECT_EQ(wait_exit_code(c.pid), 1);
  EXPECT_NE(slurp(c.output_path).find("/nonexistent/sumo"), std::string::npos);
  c = spawn({"bridge", testing::scenario_path("pose.sumocfg"), "--steps", "5", "--trace",
             out("trace.txt")},
            out("d.txt"));
  EXPECT_EQ(wait_exit_code(c.pid), 1);
  EXPECT_NE(slurp(c.output_path).find(".csv or .jsonl"), std::string::npos);
}

// SIGINT and SIGTERM both stop the run cleanly: summary written, SUMO gone (the socket
// transport's child, or libsumo's simulation inside the process), then exit 128 +
// signal (130 / 143; before, 0, as if the run had been whole).
void stops_cleanly_on(int sig, const std::function<std::string(const std::string&)>& out,
                      const std::string& transport = "socket") {
  const Child c =
      spawn({"bridge", testing::scenario_path("pose.sumocfg"), "--steps", "100000000", "--out",
             out("run"), "--trace", out("t.csv"), "--sumo-transport", transport},
            out("stdout.txt"));
  const pid_t sumo = transport == "socket" ? sumo_child_of(c.pid) : 0;
  if (transport == "socket") {
    ASSERT_GT(sumo, 0);
  }
  ASSERT_TRUE(grows_past(out("t.csv"), 1000, 30.0)) << "the run never started stepping";
  ::kill(c.pid, sig);
  EXPECT_EQ(wait_exit_code(c.pid), 128 + sig) << slurp(c.output_path);
  const auto s = nlohmann::json::parse(slurp(out("run/summary.json")));
  EXPECT_EQ(s["interrupted"], true);
  EXPECT_GT(s["steps"].get<int>(), 0);
  EXPECT_EQ(s.value("sumo_transport", ""), transport);
  if (sumo > 0) {
    EXPECT_TRUE(becomes_dead(sumo, 3.0));
  }
}

TEST_F(BridgeCli, SigintStopsCleanlyWithSummary) {
  stops_cleanly_on(SIGINT, [this](const std::string& n) { return out(n); });
}

TEST_F(BridgeCli, SigtermStopsCleanlyWithSummary) {
  stops_cleanly_on(SIGTERM, [this](const std::string& n) { return out(n); });
}

TEST_F(BridgeCli, SigintStopsAnInProcessSumoCleanly) {
  stops_cleanly_on(
      SIGINT, [this](const std::string& n) { return out(n); }, "libsumo");
}

TEST_F(BridgeCli, InProcessSumoErrorExitsOneAndKeepsResults) {
  // midrun_error: SUMO refuses a route at step 11; libsumo throws inside this process.
  const Child c = spawn({"bridge", testing::scenario_path("midrun_error.sumocfg"), "--steps", "100",
                         "--out", out("run"), "--trace", out("t.csv")},
                        out("stdout.txt"));
  EXPECT_EQ(wait_exit_code(c.pid), 1);
  const std::string output = slurp(c.output_path);
  EXPECT_NE(output.find("coopsim: error: "), std::string::npos) << output;
  EXPECT_NE(output.find("SUMO (libsumo) failed stepping at step 11"), std::string::npos) << output;
  EXPECT_NE(output.find("no_such_edge"), std::string::npos) << output;
  const auto s = nlohmann::json::parse(slurp(out("run/summary.json")));
  EXPECT_EQ(s["steps"], 10);
  EXPECT_EQ(s.value("sumo_transport", ""), "libsumo");
  EXPECT_NE(s.value("error", "").find("no_such_edge"), std::string::npos);
  std::ifstream trace(out("t.csv"));
  int lines = 0;
  for (std::string line; std::getline(trace, line);) ++lines;
  EXPECT_EQ(lines, 1 + 10) << "the header and the 10 steps written before the error";
}

TEST_F(BridgeCli, SumoDiesWithKilledCoopsim) {
  const Child c = spawn({"bridge", testing::scenario_path("pose.sumocfg"), "--steps", "100000000",
                         "--sumo-transport", "socket"},
                        out("stdout.txt"));
  const pid_t sumo = sumo_child_of(c.pid);
  ASSERT_GT(sumo, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(c.pid, SIGKILL);
  EXPECT_EQ(wait_exit_code(c.pid), 128 + SIGKILL);
  EXPECT_TRUE(becomes_dead(sumo, 3.0)) << "PR_SET_PDEATHSIG must take SUMO down";
}

TEST_F(BridgeCli, KilledSumoExitsOneAndKeepsResults) {
  const Child c =
      spawn({"bridge", testing::scenario_path("pose.sumocfg"), "--steps", "100000000", "--out",
             out("run"), "--trace", out("t.csv"), "--sumo-transport", "socket"},
            out("stdout.txt"));
  const pid_t sumo = sumo_child_of(c.pid);
  ASSERT_GT(sumo, 0);
  ASSERT_TRUE(grows_past(out("t.csv"), 1000, 30.0)) << "the run never started stepping";
  ::kill(sumo, SIGKILL);
  EXPECT_EQ(wait_exit_code(c.pid), 1);
  const std::string output = slurp(c.output_path);
  EXPECT_NE(output.find("killed by signal 9"), std::string::npos) << output;
  EXPECT_NE(output.find("sumo.log"), std::string::npos) << output;
  const auto s = nlohmann::json::parse(slurp(out("run/summary.json")));
  EXPECT_GT(s["steps"].get<int>(), 0);
  EXPECT_NE(s["error"].get<std::string>().find("killed by signal 9"), std::string::npos);
  EXPECT_GT(fs::file_size(out("t.csv")), 100u);
}

}  // namespace
}  // namespace coopsim::sim_bridge
