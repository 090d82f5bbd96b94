// Test helper process for the DDS Security tests (dds_security_test.cpp): a second
// participant on the loopback network, plain or secured, that publishes coopsim_features
// as `owner` in partition `owner` (as a secured CAV's writer does) and counts the
// features it hears from anyone else. It prints "wrote W received R" and exits 0; 3 when
// its writer is refused (the reason on stderr), 1 on any other error.
//   comm_secure_peer <domain_id> <tag> <seconds> <owner> [<pki_dir> <identity>]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "coopsim/comm/cell_mask.hpp"
#include "coopsim/comm/endpoint.hpp"

using namespace coopsim::comm;

namespace {
FeatureMsg features(const std::string& sender, int64_t step) {
  FeatureMsg m;
  m.sender = sender;
  m.step = step;
  m.rows = m.cols = 64;
  m.cell_m = 0.4;
  m.channels = 1;
  m.sampling_ratio = 1.0f;
  m.quantization = Quantization::int8;
  m.scales = {1.0f};
  m.cell_mask = encode_cell_mask({1, 2, 3}, 64u * 64u);
  m.values = {1, 2, 3};
  return m;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 5 && argc != 7) {
    std::fprintf(stderr,
                 "usage: comm_secure_peer <domain_id> <tag> <seconds> <owner> [<pki_dir> "
                 "<identity>]\n");
    return 2;
  }
  try {
    ParticipantConfig cfg;
    cfg.domain_id = static_cast<uint32_t>(std::atoi(argv[1]));
    cfg.domain_tag = argv[2];
    cfg.owner_partitions = true;  // a plain peer laid out exactly like a secured one
    if (argc == 7) cfg.security = {argv[5], argv[6]};
    const std::string owner = argv[4];
    const auto end = Clock::now() + std::chrono::seconds(std::atoi(argv[3]));
    Participant p(cfg);
    Reader<FeatureMsg> reader(p);
    std::unique_ptr<Writer<FeatureMsg>> writer;
    try {
      writer = std::make_unique<Writer<FeatureMsg>>(p, owner);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "comm_secure_peer: %s\n", e.what());
      return 3;
    }
    std::vector<FeatureMsg> got;
    int64_t wrote = 0, received = 0;
    while (Clock::now() < end) {
      writer->write(features(owner, ++wrote));
      reader.wait(std::chrono::milliseconds(20));
      got.clear();
      reader.take_all(got);
      for (const auto& m : got) received += m.sender != owner;
    }
    std::printf("wrote %lld received %lld\n", static_cast<long long>(wrote),
                static_cast<long long>(received));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "comm_secure_peer: %s\n", e.what());
    return 1;
  }
}
