// The two binaries (apps/torch_forward.hpp): the light `coopsim` runs the commands that
// need no model without libtorch in the process, and hands the others to coopsim-torch
// with the same arguments. Checked on the real binaries and a running server's maps.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "coopsim/test_support/paths.hpp"
#include "coopsim/test_support/process.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim {
namespace {

using test_support::run_coopsim;

std::string maps_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/maps");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(LightBinary, ARunningServerMapsNoTorch) {
  const test_support::TempDir dir;
  const std::string log = dir / "server.log";
  const pid_t pid = test_support::spawn(
      {test_support::coopsim_binary(), "server", "--http", "127.0.0.1:0", "--db", dir / "runs.db"},
      log);
  // Wait for the listening line: by then every library the server uses is mapped.
  std::string out;
  for (int i = 0; i < 200 && out.find("coopsim server: http://") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::ifstream f(log);
    out.assign(std::istreambuf_iterator<char>(f), {});
  }
  const std::string maps = maps_of(pid);
  ::kill(pid, SIGTERM);
  test_support::wait_code(pid);
  ASSERT_NE(out.find("coopsim server: http://"), std::string::npos) << out;
  ASSERT_NE(maps.find("libc.so"), std::string::npos) << "maps not read";
  EXPECT_EQ(maps.find("libtorch"), std::string::npos) << "torch mapped in coopsim server";
  EXPECT_EQ(maps.find("libc10"), std::string::npos);
  EXPECT_EQ(maps.find("libsumocpp"), std::string::npos) << "libsumo loaded by a server";
}

TEST(LightBinary, ModelCommandsRunInCoopsimTorch) {
  // `run --help` is answered by coopsim-torch (the light binary has no run options).
  const auto help = run_coopsim("run --help");
  EXPECT_EQ(help.rc, 0) << help.output;
  EXPECT_NE(help.output.find("--method"), std::string::npos) << help.output;
  EXPECT_NE(help.output.find("--sumo-transport"), std::string::npos) << help.output;
  // A usage error keeps its exit code through the hand-over.
  EXPECT_EQ(run_coopsim("--log-level warn run").rc, 2);
  // bridge --domain is the distributed bridge: coopsim-torch's options.
  const auto domain_help = run_coopsim("bridge --domain 3 --help");
  EXPECT_EQ(domain_help.rc, 0);
  EXPECT_NE(domain_help.output.find("--agent-processes"), std::string::npos) << domain_help.output;
  // The light binary lists every command and answers its own.
  const auto top = run_coopsim("--help");
  EXPECT_EQ(top.rc, 0);
  for (const char* c : {"run", "agent", "eval", "train", "gen-data", "lidar", "bridge", "world",
                        "scenario", "server", "report", "version"})
    EXPECT_NE(top.output.find(c), std::string::npos) << c << "\n" << top.output;
  const auto bridge_help = run_coopsim("bridge --help");
  EXPECT_EQ(bridge_help.output.find("--agent-processes"), std::string::npos)
      << "plain bridge help comes from the light binary";
}

TEST(LightBinary, AMissingCoopsimTorchIsAClearError) {
  const auto r = run_coopsim("run x.yaml", "COOPSIM_TORCH_BINARY=/nonexistent/coopsim-torch");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("/nonexistent/coopsim-torch"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace coopsim
