// Several processes over real loopback DDS (the default multicast-on-lo config): feature
// messages, including a 106 KB one, come back intact from separate echo processes, and
// more than the 10 processes unicast-only loopback discovery allows find each other.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <map>
#include <string>
#include <thread>

#include "coopsim/comm/endpoint.hpp"
#include "test_messages.hpp"

using namespace coopsim::comm;
using namespace coopsim::comm::testing;
using namespace std::chrono_literals;

extern char** environ;

namespace {

pid_t spawn_echo(uint32_t domain, int count, int timeout_s, const std::string& tag = kTestTag) {
  const std::string exe = std::string(COOPSIM_BINARY_DIR) + "/bin/comm_echo";
  const std::string d = std::to_string(domain), c = std::to_string(count),
                    t = std::to_string(timeout_s);
  char* argv[] = {const_cast<char*>(exe.c_str()),
                  const_cast<char*>(d.c_str()),
                  const_cast<char*>(c.c_str()),
                  const_cast<char*>(t.c_str()),
                  tag.empty() ? nullptr : const_cast<char*>(tag.c_str()),
                  nullptr};
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv, environ), 0) << exe;
  return pid;
}

int exit_code(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}
bool exited_ok(pid_t pid) {
  return exit_code(pid) == 0;
}

bool is_echo(const FeatureMsg& m) {
  return m.sender.rfind("echo_", 0) == 0;
}

}  // namespace

TEST(CommProcess, FeaturesRoundTripThroughAnotherProcess) {
  // The echo exits as soon as it has echoed all 3; its 30 s deadline only bounds a
  // failing run (8 s made it give up under load before discovery had finished).
  const pid_t pid = spawn_echo(110, 3, 30);
  ParticipantConfig cfg = domain(110);
  cfg.ignore_own_samples = true;
  Participant p(cfg);
  Reader<FeatureMsg> reader(p);
  Writer<FeatureMsg> writer(p);
  ASSERT_TRUE(writer.wait_for_readers(1, 8s));
  ASSERT_TRUE(reader.wait_for_writers(1, 8s));

  // 2944 cells x (16 channels x fp16 + index): the ~106 KB message of the benchmark.
  const std::vector<FeatureMsg> sent = {
      make_features("cav_1", 1, 10), make_features("cav_1", 2, 2944), make_features("cav_2", 3, 0)};
  std::vector<FeatureMsg> echoes;
  for (size_t i = 0; i < sent.size(); ++i) {
    writer.write(sent[i]);
    const auto deadline = Clock::now() + 5s;
    std::vector<FeatureMsg> got;
    while (echoes.size() <= i && Clock::now() < deadline) {
      reader.wait(50ms);
      got.clear();
      reader.take_all(got);
      for (auto& g : got) {
        if (is_echo(g)) echoes.push_back(std::move(g));
      }
    }
  }
  ASSERT_EQ(echoes.size(), sent.size());
  const std::string echo_name = "echo_" + std::to_string(pid);
  for (size_t i = 0; i < sent.size(); ++i) {
    FeatureMsg expect = sent[i];
    expect.sender = echo_name;
    expect_features_eq(echoes[i], expect);
  }
  EXPECT_TRUE(exited_ok(pid));
}

TEST(CommProcess, TwelveProcessesDiscoverEachOtherOnLoopback) {
  constexpr int kEchoes = 11;  // + this process = 12 participants, over the unicast 10
  std::vector<pid_t> pids;
  for (int i = 0; i < kEchoes; ++i) pids.push_back(spawn_echo(111, 1, 30));
  ParticipantConfig cfg = domain(111);
  cfg.ignore_own_samples = true;
  Participant p(cfg);
  Reader<FeatureMsg> reader(p);
  Writer<FeatureMsg> writer(p);
  ASSERT_TRUE(writer.wait_for_readers(kEchoes, 8s)) << writer.matched_readers();
  ASSERT_TRUE(reader.wait_for_writers(kEchoes, 8s));
  writer.write(make_features("cav_1", 1, 100));
  std::map<std::string, FeatureMsg> echoes;  // one per echo process
  std::vector<FeatureMsg> got;
  const auto deadline = Clock::now() + 5s;
  while (echoes.size() < size_t(kEchoes) && Clock::now() < deadline) {
    reader.wait(50ms);
    got.clear();
    reader.take_all(got);
    for (auto& g : got) {
      if (is_echo(g)) echoes[g.sender] = std::move(g);
    }
  }
  EXPECT_EQ(echoes.size(), size_t(kEchoes));
  for (pid_t pid : pids) {
    ASSERT_TRUE(echoes.count("echo_" + std::to_string(pid))) << pid;
    FeatureMsg expect = make_features("cav_1", 1, 100);
    expect.sender = "echo_" + std::to_string(pid);
    expect_features_eq(echoes["echo_" + std::to_string(pid)], expect);
    EXPECT_TRUE(exited_ok(pid));
  }
}

TEST(CommProcess, DomainTagSeparatesRunsSharingADomainId) {
  const pid_t same = spawn_echo(112, 1, 6, "run-a");
  const pid_t other = spawn_echo(112, 1, 3, "run-b");
  ParticipantConfig cfg = domain(112);
  cfg.domain_tag = "run-a";
  cfg.ignore_own_samples = true;
  Participant p(cfg);
  Reader<FeatureMsg> reader(p);
  Writer<FeatureMsg> writer(p);
  ASSERT_TRUE(writer.wait_for_readers(1, 8s));
  ASSERT_TRUE(reader.wait_for_writers(1, 8s));
  std::this_thread::sleep_for(1s);  // time for the other run to be (wrongly) discovered
  EXPECT_EQ(writer.matched_readers(), 1u);
  writer.write(make_features("cav_1", 1, 10));
  std::vector<FeatureMsg> got, echoes;
  const auto deadline = Clock::now() + 1500ms;
  while (Clock::now() < deadline) {
    reader.wait(50ms);
    got.clear();
    reader.take_all(got);
    for (auto& g : got) echoes.push_back(std::move(g));
  }
  ASSERT_EQ(echoes.size(), 1u);
  EXPECT_EQ(echoes[0].sender, "echo_" + std::to_string(same));
  EXPECT_EQ(exit_code(same), 0);
  EXPECT_EQ(exit_code(other), 1);  // heard nothing, echoed nothing
}
