// Two processes over real loopback DDS (the default multicast-on-lo config): a feature
// message, including a 106 KB one, comes back from a separate echo process intact.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <string>

#include "coopsim/comm/endpoint.hpp"
#include "test_messages.hpp"

using namespace coopsim::comm;
using namespace coopsim::comm::testing;
using namespace std::chrono_literals;

extern char** environ;

TEST(CommProcess, FeaturesRoundTripThroughAnotherProcess) {
  const std::string exe = std::string(COOPSIM_BINARY_DIR) + "/bin/comm_echo";
  const std::string domain = "110", count = "3", timeout_s = "8";
  char* argv[] = {const_cast<char*>(exe.c_str()), const_cast<char*>(domain.c_str()),
                  const_cast<char*>(count.c_str()), const_cast<char*>(timeout_s.c_str()), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv, environ), 0) << exe;

  ParticipantConfig cfg;
  cfg.domain_id = 110;
  Participant p(cfg);
  Reader<FeatureMsg> reader(p);
  Writer<FeatureMsg> writer(p);
  // Our own reader matches too: wait for the echo's reader and writer as well.
  ASSERT_TRUE(writer.wait_for_readers(2, 8s));
  ASSERT_TRUE(reader.wait_for_writers(2, 8s));

  // 2944 cells x (16 channels x fp16 + index): the ~106 KB message of the benchmark.
  const std::vector<FeatureMsg> sent = {
      make_features("cav_1", 1, 10), make_features("cav_1", 2, 2944), make_features("cav_2", 3, 0)};
  std::vector<FeatureMsg> echoes;
  for (const auto& m : sent) {
    writer.write(m);
    const auto deadline = Clock::now() + 5s;
    std::vector<FeatureMsg> got;
    while (echoes.size() < size_t(&m - &sent[0]) + 1 && Clock::now() < deadline) {
      reader.wait(50ms);
      got.clear();
      reader.take_all(got);
      for (auto& g : got) {
        if (g.sender == "echo") echoes.push_back(std::move(g));
      }
    }
  }
  ASSERT_EQ(echoes.size(), sent.size());
  for (size_t i = 0; i < sent.size(); ++i) {
    FeatureMsg expect = sent[i];
    expect.sender = "echo";
    expect_features_eq(echoes[i], expect);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}
