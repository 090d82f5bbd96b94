// Participant: config checks, the generated Cyclone XML, the `dds` YAML block, and
// ignore_own_samples on real DDS.
#include <gtest/gtest.h>

#include <chrono>

#include "coopsim/comm/endpoint.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/yaml_config.hpp"
#include "test_messages.hpp"

using namespace coopsim::comm;
using namespace coopsim::comm::testing;
using namespace std::chrono_literals;

TEST(CommParticipant, BadConfigIsAnError) {
  ParticipantConfig c;
  c.domain_id = 233;
  EXPECT_THROW({ Participant p(c); }, coopsim::Error);
  c.domain_id = 105;
  c.peers = {"bad\"peer"};
  EXPECT_THROW({ Participant p(c); }, coopsim::Error);
  // A second participant of the same domain with a different config is refused.
  Participant ok(domain(106));
  ParticipantConfig other = domain(106);
  other.multicast = false;
  EXPECT_THROW({ Participant p(other); }, coopsim::Error);
}

TEST(CommParticipant, UnknownInterfaceIsNamedWithTheHostsInterfaces) {
  // Before: Cyclone logged "does not match an available interface" and the error was
  // only "dds create_domain (domain 115): Error".
  EXPECT_EQ(network_interface_problem(""), "");
  EXPECT_EQ(network_interface_problem("lo"), "");
  const std::string why = network_interface_problem("nosuchif0");
  EXPECT_EQ(why.rfind("no such network interface (have: ", 0), 0u) << why;
  EXPECT_NE(why.find("lo"), std::string::npos) << why;
  ParticipantConfig c = domain(115);
  c.interface_name = "nosuchif0";
  try {
    Participant p(c);
    ADD_FAILURE() << "a participant on a missing interface";
  } catch (const coopsim::Error& e) {
    EXPECT_EQ(std::string(e.what()), "comm participant: interface nosuchif0: " + why);
  }
}

TEST(CommParticipant, ConfigXmlDeclaresLoopbackMulticastAndPeers) {
  ParticipantConfig c;
  const std::string xml = cyclone_config_xml(c);
  EXPECT_NE(xml.find("<NetworkInterface name=\"lo\" multicast=\"true\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<MaxAutoParticipantIndex>119</MaxAutoParticipantIndex>"), std::string::npos);
  c.interface_name = "eth0";
  c.multicast = false;
  c.peers = {"10.0.0.2", "host-b"};
  const std::string x2 = cyclone_config_xml(c);
  EXPECT_NE(x2.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  EXPECT_NE(x2.find("<Peer address=\"10.0.0.2\"/><Peer address=\"host-b\"/>"), std::string::npos);
}

TEST(CommParticipant, IgnoreOwnSamplesSkipsOnlyThisParticipantsWriters) {
  ParticipantConfig quiet = domain(107);
  quiet.ignore_own_samples = true;
  Participant a(quiet), b(domain(107));
  Reader<ReadyMsg> own_reader(a), other_reader(b);
  Writer<ReadyMsg> writer(a);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  ASSERT_TRUE(other_reader.wait_for_writers(1, 5s));
  writer.write(ReadyMsg{"cav_1", 3});
  std::vector<ReadyMsg> got;
  ASSERT_TRUE(other_reader.wait(5s));
  other_reader.take_all(got);
  ASSERT_EQ(got.size(), 1u);
  // The other participant's copy has arrived; the own reader got nothing, and never
  // matched the own writer.
  EXPECT_FALSE(own_reader.wait(200ms));
  EXPECT_EQ(own_reader.take_all(got), 0u);
  EXPECT_EQ(writer.matched_readers(), 1u);
  // Without the option a participant hears its own writers.
  Reader<ReadyMsg> b_reader(b);
  Writer<ReadyMsg> b_writer(b);
  ASSERT_TRUE(b_writer.wait_for_readers(3, 5s));  // b's two readers and a's one
  b_writer.write(ReadyMsg{"cav_2", 4});
  got.clear();
  ASSERT_TRUE(b_reader.wait(5s));
  b_reader.take_all(got);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].agent, "cav_2");
}

TEST(CommParticipant, LoadsTheDdsBlock) {
  auto r = coopsim::YamlReader::load_string(
      "dds: {domain_id: 7, interface: eth0, multicast: false, peers: [10.0.0.2, host-b],"
      " max_participants: 20, ignore_own_samples: true}\n",
      "run.yaml");
  auto block = r.child("dds");
  const ParticipantConfig c = load_participant_config(block);
  EXPECT_EQ(c.domain_id, 7u);
  EXPECT_EQ(c.interface_name, "eth0");
  EXPECT_FALSE(c.multicast);
  EXPECT_EQ(c.peers, std::vector<std::string>({"10.0.0.2", "host-b"}));
  EXPECT_EQ(c.max_participants, 20u);
  EXPECT_TRUE(c.large_samples);
  EXPECT_TRUE(c.ignore_own_samples);
  auto error_of = [](const std::string& text) {
    try {
      auto rr = coopsim::YamlReader::load_string(text, "run.yaml");
      load_participant_config(rr);
    } catch (const coopsim::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("domain_id: 300\n").find("run.yaml: domain_id"), std::string::npos);
  EXPECT_NE(error_of("peers: 10.0.0.2\n").find("run.yaml: peers"), std::string::npos);
  EXPECT_NE(error_of("domian_id: 3\n").find("domian_id: unknown key"), std::string::npos);
}

TEST(CommParticipant, BadPeerInTheDdsBlockNamesTheBlock) {
  auto r = coopsim::YamlReader::load_string("dds: {peers: ['a<b']}\n", "run.yaml");
  auto block = r.child("dds");
  try {
    load_participant_config(block);
    ADD_FAILURE() << "no error";
  } catch (const coopsim::Error& e) {
    EXPECT_NE(std::string(e.what()).find("run.yaml: dds: peers"), std::string::npos) << e.what();
  }
}

TEST(CommParticipant, DomainTagsKeepRunsApart) {
  ParticipantConfig run_a = domain(113);
  run_a.domain_tag = "run-a";
  // Same-tag participants match (the cross-tag check needs a second process: see
  // comm_process_test.cpp).
  Participant a1(run_a), a2(run_a);
  Reader<ReadyMsg> r(a2);
  Writer<ReadyMsg> w(a1);
  ASSERT_TRUE(w.wait_for_readers(1, 5s));
  EXPECT_NE(cyclone_config_xml(run_a).find("<Tag>run-a</Tag>"), std::string::npos);
  ParticipantConfig bad = domain(114);
  bad.domain_tag = "a<b";
  EXPECT_THROW({ Participant p(bad); }, coopsim::Error);
}
