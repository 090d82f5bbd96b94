// A stop signal during a wait that comes before the run itself: the distributed bridge
// waiting for its agent processes (none come). Measured before: SIGTERM was ignored for
// the whole 60 s wait, then the bridge exited 1 ("fewer than 2 agent processes"), as if
// it had failed. Now it exits 143 within 2 s, its one line naming what it waited for,
// the same way a stop while connecting to SUMO does (coopsim::Interrupted).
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

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RunWaitInterrupted, SigtermWhileTheBridgeWaitsForAgentsExits143) {
  if (::access(coopsim_bin().c_str(), X_OK) != 0)
    GTEST_SKIP() << "coopsim binary not built: " << coopsim_bin();
  const std::string dir = fresh_dir("wait_interrupted");
  const std::string out = dir + "/run";
  std::vector<std::string> args = {coopsim_bin(), "bridge", urban_grid(), "--domain", "203"};
  const auto rest = bridge_args(2, 10, out, 1000);
  args.insert(args.end(), rest.begin(), rest.end());
  const pid_t pid = spawn(args, dir + "/stdout.txt");
  // The output folder is made after the stop handler is installed, just before the wait.
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (!fs::is_directory(out) && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::is_directory(out)) << slurp(dir + "/stdout.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // in the wait now
  const auto t0 = Clock::now();
  ::kill(pid, SIGTERM);
  EXPECT_EQ(wait_code(pid), 143) << slurp(dir + "/stdout.txt");
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 2.0);
  EXPECT_NE(slurp(dir + "/stdout.txt")
                .find("coopsim: coopsim bridge --domain: stopped by a signal while waiting for 2 "
                      "agent processes"),
            std::string::npos)
      << slurp(dir + "/stdout.txt");
}

}  // namespace
}  // namespace coopsim::jobs
