// Real Cyclone DDS on loopback: every topic round-trips between two participants and
// the received struct equals the sent one field by field.
#include <gtest/gtest.h>

#include <chrono>

#include "coopsim/comm/endpoint.hpp"
#include "test_messages.hpp"

using namespace coopsim::comm;
using namespace coopsim::comm::testing;
using namespace std::chrono_literals;

namespace {

// Writes `sent` on a fresh writer of participant a and takes it on participant b.
template <class Msg>
Msg round_trip(Participant& a, Participant& b, const Msg& sent) {
  Reader<Msg> reader(b);
  Writer<Msg> writer(a);
  EXPECT_TRUE(writer.wait_for_readers(1, 5s));
  EXPECT_TRUE(reader.wait_for_writers(1, 5s));
  writer.write(sent);
  std::vector<Msg> got;
  const auto deadline = Clock::now() + 5s;
  while (got.empty() && Clock::now() < deadline) {
    reader.wait(100ms);
    reader.take_all(got);
  }
  EXPECT_EQ(got.size(), 1u);
  return got.empty() ? Msg{} : got.front();
}

ParticipantConfig domain(uint32_t id) {
  ParticipantConfig c;
  c.domain_id = id;
  return c;
}

}  // namespace

TEST(CommRoundTrip, FeaturesSmallAndLarge) {
  Participant a(domain(101)), b(domain(101));
  for (uint32_t cells : {0u, 3u, 3000u}) {  // 3000 cells x 16 ch fp16 = 96 KB + 12 KB indices
    const FeatureMsg sent = make_features("cav_7", 42, cells);
    const FeatureMsg got = round_trip(a, b, sent);
    expect_features_eq(got, sent);
  }
}
