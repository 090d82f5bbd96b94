// `coopsim run --sumo-transport socket` with its SUMO child stopped (SIGSTOP) after a
// few steps. Measured before: the run blocked forever in the step's recv(), ignored
// SIGTERM and wrote no summary.json. Now (a) with --sumo-timeout-s 2 it ends with exit 1
// and the error naming the command, within the timeout plus a margin, keeping
// summary.json and the jsonl files; (b) SIGTERM ends it with 143 within 2 s. The SUMO
// child is gone after both.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "process_test_util.hpp"

namespace coopsim::jobs {
namespace {

using namespace testing;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The `sumo` among `pid`'s children (/proc/<pid>/task/*/children), or -1.
pid_t sumo_child_of(pid_t pid) {
  const fs::path tasks = "/proc/" + std::to_string(pid) + "/task";
  std::error_code ec;
  for (const auto& task : fs::directory_iterator(tasks, ec)) {
    std::ifstream children(task.path() / "children");
    for (pid_t child; children >> child;) {
      std::ifstream comm("/proc/" + std::to_string(child) + "/comm");
      std::string name;
      if (std::getline(comm, name) && name == "sumo") return child;
    }
  }
  return -1;
}

bool gone(pid_t pid) {  // reaped, or a zombie about to be
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;
  const auto paren = line.rfind(')');
  return paren != std::string::npos && paren + 2 < line.size() && line[paren + 2] == 'Z';
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class RunStuckSumo : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::access(coopsim_bin().c_str(), X_OK) != 0)
      GTEST_SKIP() << "coopsim binary not built: " << coopsim_bin();
    dir_ = fresh_dir(std::string("stuck_sumo_") +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }

  // Starts the run, waits for 3 steps (a connectivity line each), stops its SUMO child;
  // returns the child.
  pid_t start_and_stop_sumo(const std::vector<std::string>& extra, std::uint32_t domain) {
    std::vector<std::string> args = {coopsim_bin(),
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
                                     std::to_string(domain),
                                     "--png-frames",
                                     "0",
                                     "--no-progress",
                                     "--sumo-transport",
                                     "socket",
                                     "--out",
                                     dir_};
    args.insert(args.end(), extra.begin(), extra.end());
    pid_ = spawn(args, dir_ + "/stdout.txt");
    const auto deadline = Clock::now() + std::chrono::seconds(90);
    while (read_jsonl(dir_ + "/connectivity.jsonl").size() < 3 && Clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const pid_t sumo = sumo_child_of(pid_);
    EXPECT_GT(sumo, 0) << slurp(dir_ + "/stdout.txt");
    if (sumo > 0) ::kill(sumo, SIGSTOP);
    return sumo;
  }

  std::string dir_;
  pid_t pid_ = -1;
};

TEST_F(RunStuckSumo, TimeoutEndsTheRunWithTheErrorAndKeepsItsFiles) {
  const pid_t sumo = start_and_stop_sumo({"--sumo-timeout-s", "2"}, 197);
  ASSERT_GT(sumo, 0);
  const auto t0 = Clock::now();
  EXPECT_EQ(wait_code(pid_), 1);
  // The step under way when SUMO stopped waits the 2 s, then the summary and teardown.
  EXPECT_LT(seconds_since(t0), 2.0 + 4.0);
  const std::string output = slurp(dir_ + "/stdout.txt");
  // SUMO stops between any two commands of a step: the step itself or a CAV's speed.
  EXPECT_NE(output.find("coopsim: error: coopsim run: "), std::string::npos) << output;
  EXPECT_NE(output.find(") within 2 s (--sumo-timeout-s); sumo (pid " + std::to_string(sumo) +
                        ", stopped) killed"),
            std::string::npos)
      << output;
  const auto s = read_json(dir_ + "/summary.json");
  EXPECT_NE(s.value("error", "").find(" did not answer command 0x"), std::string::npos)
      << s.dump(1);
  EXPECT_EQ(s["interrupted"], false);
  const int steps = s["steps"].get<int>();
  EXPECT_GE(steps, 3);
  EXPECT_EQ(read_jsonl(dir_ + "/connectivity.jsonl").size(), static_cast<size_t>(steps));
  EXPECT_EQ(read_jsonl(dir_ + "/perception.jsonl").size(),
            read_jsonl(dir_ + "/timings.jsonl").size());
  EXPECT_TRUE(gone(sumo)) << "the stopped SUMO child is killed";
}

TEST_F(RunStuckSumo, SigtermEndsARunBlockedOnSumoWithin2s) {
  const pid_t sumo = start_and_stop_sumo({}, 198);  // the default 30 s timeout
  ASSERT_GT(sumo, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // blocked on the step now
  const auto t0 = Clock::now();
  ::kill(pid_, SIGTERM);
  EXPECT_EQ(wait_code(pid_), 143) << slurp(dir_ + "/stdout.txt");
  EXPECT_LT(seconds_since(t0), 2.0);
  const auto s = read_json(dir_ + "/summary.json");
  EXPECT_EQ(s["interrupted"], true);
  EXPECT_FALSE(s.contains("error")) << s.dump(1);
  EXPECT_EQ(read_jsonl(dir_ + "/connectivity.jsonl").size(), s["steps"].get<size_t>());
  EXPECT_TRUE(gone(sumo));
}

}  // namespace
}  // namespace coopsim::jobs
