// Test helper process: echoes every coopsim_features sample it receives back on the
// same topic with sender "echo_<pid>" (other fields untouched), so a test can check a
// round trip between processes over the real loopback network, not in-process delivery.
// Samples from other echo processes are not echoed.
//   comm_echo <domain_id> <count> <timeout_s> [domain_tag]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

#include "coopsim/comm/endpoint.hpp"

using namespace coopsim::comm;

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: comm_echo <domain_id> <count> <timeout_s> [domain_tag]\n");
    return 2;
  }
  try {
    ParticipantConfig cfg;
    cfg.domain_id = static_cast<uint32_t>(std::atoi(argv[1]));
    if (argc == 5) cfg.domain_tag = argv[4];
    const int count = std::atoi(argv[2]);
    const auto deadline = Clock::now() + std::chrono::seconds(std::atoi(argv[3]));
    Participant p(cfg);
    Reader<FeatureMsg> reader(p);
    Writer<FeatureMsg> writer(p);
    std::vector<FeatureMsg> got;
    const std::string me = "echo_" + std::to_string(getpid());
    int echoed = 0;
    while (echoed < count && Clock::now() < deadline) {
      reader.wait(std::chrono::milliseconds(50));
      got.clear();
      reader.take_all(got);
      for (auto& m : got) {
        if (m.sender.rfind("echo_", 0) == 0) continue;  // echoes, ours included
        m.sender = me;
        writer.write(m);
        ++echoed;
      }
    }
    return echoed == count ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "comm_echo: %s\n", e.what());
    return 1;
  }
}
