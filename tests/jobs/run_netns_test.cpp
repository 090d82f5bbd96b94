// Two hosts made of network namespaces: `coopsim bridge --domain` and one `coopsim
// agent` in namespace A, the other `coopsim agent` in namespace B, joined by a veth
// pair (10.77.0.1 <-> 10.77.0.2), DDS on the named interfaces with unicast peers. The
// run must equal the embedded run of the same seed, so every message that crosses
// the link (worlds, features both ways, perception, controls, readys) arrived intact.
//
// Needs root / CAP_NET_ADMIN and iproute2's `ip`; where a setup command fails the test
// is skipped naming that command. The namespaces (and the veth with them) are deleted
// when the test ends, also when it fails.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "coopsim/jobs/run.hpp"
#include "netns_pair.hpp"
#include "process_test_util.hpp"

namespace coopsim::jobs {
namespace {
using namespace testing;

TEST(RunNetns, BridgeAndAgentsInTwoNamespacesEqualTheEmbeddedRun) {
  const std::string& bin = coopsim_bin();
  if (::access(bin.c_str(), X_OK) != 0) GTEST_SKIP() << "coopsim binary not built: " << bin;
  const std::string dir = fresh_dir("netns");
  NetnsPair net(dir);
  if (const std::string why = net.create(); !why.empty())
    GTEST_SKIP() << "no network namespaces here: " << why;

  RunConfig emb = small_run("netns_embedded", 217, 24);
  emb.threads = 1;  // torch threads per agent equal to the agent processes' (1)
  run_embedded(emb);

  const std::string manifest = pair_manifest(dir);
  const std::string peers = "10.77.0.1,10.77.0.2";
  auto dds = [&](const std::string& iface) {
    return std::vector<std::string>{"--domain",        "218", "--domain-tag", "coopsim-netns",
                                    "--dds-interface", iface, "--dds-peers",  peers,
                                    "--azimuth-steps", "180"};
  };
  // ns A: the bridge and fill11's agent; ns B: cav0's agent. Features cross the veth
  // both ways, the world and cav0's answers once each way.
  std::vector<pid_t> agents;
  for (const auto& [cav, ns, iface] : {std::tuple{std::string("cav0"), net.b(), net.veth_b()},
                                       std::tuple{std::string("fill11"), net.a(), net.veth_a()}}) {
    std::vector<std::string> a = {"ip", "netns", "exec", ns};
    const auto agent = agent_args(bin, manifest, cav, 24, dir + "/" + cav, 60);
    a.insert(a.end(), agent.begin(), agent.end());
    for (const char* opt : {"--threads", "1", "--weights", "random"}) a.push_back(opt);
    const auto d = dds(iface);
    a.insert(a.end(), d.begin(), d.end());
    agents.push_back(spawn(a, dir + "/" + cav + ".log"));
  }
  std::vector<std::string> b = {"ip", "netns", "exec", net.a(), bin, "bridge", manifest};
  {
    const auto tail = bridge_args(2, 24, dir + "/bridge", 2000);
    b.insert(b.end(), tail.begin(), tail.end());
  }
  const auto d = dds(net.veth_a());
  b.insert(b.end(), d.begin(), d.end());
  const int bridge_rc = wait_code(spawn(b, dir + "/bridge.log"));
  EXPECT_EQ(bridge_rc, 0) << slurp(dir + "/bridge.log");
  for (pid_t p : agents) EXPECT_EQ(wait_code(p), 0);
  ASSERT_EQ(bridge_rc, 0);

  EXPECT_GT(
      expect_same_perception(emb.out_dir + "/perception.jsonl", dir + "/bridge/perception.jsonl"),
      0)
      << "no step had a partner: the link carried no features";
  const auto es = read_json(emb.out_dir + "/summary.json");
  const auto ds = read_json(dir + "/bridge/summary.json");
  for (const char* f : {"ap50", "ap70", "seg_iou", "safety", "steps"}) EXPECT_EQ(es[f], ds[f]) << f;
  EXPECT_EQ(ds["agents_not_ready"], 0);
}

}  // namespace
}  // namespace coopsim::jobs
