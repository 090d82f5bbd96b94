// Faults on the wire between two hosts (network namespaces, netns_pair.hpp), mid-run:
// packet loss (nftables, 30% of cav0's packets both ways), a slow link (a token-bucket
// shaper at 2 Mbit/s: a 40 KB feature message takes ~160 ms, so it arrives late), a
// partition (cav0's veth down) and its healing, then cav0's agent process killed and
// started again. The run goes on to its last step; the bridge records cav0 as not ready
// while it is cut off; after the partition heals, and again after the restart, cav0's
// agent answers at the current step (it runs the newest world, not the backlog) and its
// features reach fill11 again.
//
// Linux's netem qdisc (delay/loss) is not in every kernel (this machine's has
// CONFIG_NET_SCH_NETEM off), so loss is an nftables rule and delay is queueing behind
// a rate limit; where `nft` or `tc` cannot act the test is skipped naming the command.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <thread>

#include "netns_pair.hpp"
#include "process_test_util.hpp"

namespace coopsim::jobs {
namespace {
using namespace testing;

// The bridge's last step written to connectivity.jsonl (one line per step), 0 if none.
int bridge_step(const std::string& dir) {
  std::ifstream f(dir + "/connectivity.jsonl");
  std::string line, last;
  while (std::getline(f, line))
    if (!line.empty()) last = line;
  if (last.empty()) return 0;
  try {
    return nlohmann::json::parse(last).value("step", 0);
  } catch (const nlohmann::json::exception&) {
    return 0;  // a line being written
  }
}

bool wait_for_step(const std::string& dir, int step, int timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (bridge_step(dir) >= step) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

TEST(RunNetnsFaults, LossSlowLinkPartitionAndARestartedAgentAreSurvived) {
  const std::string& bin = coopsim_bin();
  if (::access(bin.c_str(), X_OK) != 0) GTEST_SKIP() << "coopsim binary not built: " << bin;
  const std::string dir = fresh_dir("netns_faults");
  NetnsPair net(dir);
  if (const std::string why = net.create(); !why.empty())
    GTEST_SKIP() << "no network namespaces here: " << why;
  const std::string in_b = "ip netns exec " + net.b() + " ";
  const std::string log = dir + "/faults.log";
  auto fault = [&](const std::string& cmd) { return shell(cmd, log) == 0; };
  // Probe the tools first, so a machine without them skips instead of failing midway.
  if (!fault(in_b + "nft add table inet coopsim_probe") ||
      !fault(in_b + "nft delete table inet coopsim_probe"))
    GTEST_SKIP() << "no nftables in a namespace here: " << slurp(log);

  constexpr int kSteps = 90;
  const std::string manifest = pair_manifest(dir);
  auto dds = [&](const std::string& iface) {
    return std::vector<std::string>{"--domain",        "219", "--domain-tag", "coopsim-faults",
                                    "--dds-interface", iface, "--dds-peers",  "10.77.0.1,10.77.0.2",
                                    "--azimuth-steps", "180"};
  };
  auto agent = [&](const std::string& cav, const std::string& ns, const std::string& iface,
                   const std::string& out) {
    std::vector<std::string> a = {"ip", "netns", "exec", ns};
    const auto args = agent_args(bin, manifest, cav, kSteps, out, 60, 300);
    a.insert(a.end(), args.begin(), args.end());
    for (const char* opt : {"--threads", "1", "--weights", "random"}) a.push_back(opt);
    const auto d = dds(iface);
    a.insert(a.end(), d.begin(), d.end());
    return spawn(a, out + ".log");
  };
  pid_t cav0 = agent("cav0", net.b(), net.veth_b(), dir + "/cav0");
  const pid_t fill11 = agent("fill11", net.a(), net.veth_a(), dir + "/fill11");
  std::vector<std::string> b = {"ip", "netns", "exec", net.a(), bin, "bridge", manifest};
  const auto tail = bridge_args(2, kSteps, dir + "/bridge", 600);
  b.insert(b.end(), tail.begin(), tail.end());
  const auto d = dds(net.veth_a());
  b.insert(b.end(), d.begin(), d.end());
  const pid_t bridge = spawn(b, dir + "/bridge.log");
  const std::string bdir = dir + "/bridge";
  const int wait_s = 60 * time_scale();

  // fill11 departs at step 18 (pair_manifest): the link carries features from 19 on.
  // Each fault starts when the bridge has written the step named, and the step the
  // bridge had reached when it took effect is kept: the expectations count from those.
  // Steps 25-: 30% of cav0's packets dropped, both ways.
  ASSERT_TRUE(wait_for_step(bdir, 25, wait_s)) << slurp(dir + "/bridge.log");
  ASSERT_TRUE(fault(in_b + "nft add table inet coopsim_loss")) << slurp(log);
  for (const char* hook : {"input", "output"}) {
    ASSERT_TRUE(fault(in_b + "nft add chain inet coopsim_loss " + hook + " '{ type filter hook " +
                      hook + " priority 0; }'"))
        << slurp(log);
    ASSERT_TRUE(fault(in_b + "nft add rule inet coopsim_loss " + hook +
                      " meta l4proto udp numgen random mod 10 '<' 3 drop"))
        << slurp(log);
  }
  // Steps 33-: no loss, a 2 Mbit/s link out of cav0's host.
  ASSERT_TRUE(wait_for_step(bdir, 33, wait_s));
  ASSERT_TRUE(fault(in_b + "nft delete table inet coopsim_loss")) << slurp(log);
  const bool shaped = fault(in_b + "tc qdisc add dev " + net.veth_b() +
                            " root tbf rate 2mbit burst 32kb latency 400ms");
  // Steps 41-: partitioned (cav0's veth down), then healed.
  ASSERT_TRUE(wait_for_step(bdir, 41, wait_s));
  if (shaped) fault(in_b + "tc qdisc del dev " + net.veth_b() + " root");
  ASSERT_TRUE(fault("ip -n " + net.b() + " link set " + net.veth_b() + " down")) << slurp(log);
  const int cut = bridge_step(bdir);
  ASSERT_TRUE(wait_for_step(bdir, cut + 9, wait_s));
  ASSERT_TRUE(fault("ip -n " + net.b() + " link set " + net.veth_b() + " up")) << slurp(log);
  const int healed = bridge_step(bdir);
  // cav0's agent killed, then started again (a fresh process, its own output folder).
  ASSERT_TRUE(wait_for_step(bdir, healed + 11, wait_s));
  ::kill(cav0, SIGKILL);
  EXPECT_EQ(wait_code(cav0), 128 + SIGKILL);
  const int killed = bridge_step(bdir);
  ASSERT_TRUE(wait_for_step(bdir, killed + 3, wait_s));
  const int restarted = bridge_step(bdir);
  cav0 = agent("cav0", net.b(), net.veth_b(), dir + "/cav0_again");
  std::printf(
      "faults: loss from step 25, slow link from 33%s, cut at %d, healed at %d, "
      "killed at %d, restarted at %d\n",
      shaped ? "" : " (tc refused: not shaped)", cut, healed, killed, restarted);

  const int bridge_rc = wait_code(bridge);
  EXPECT_EQ(bridge_rc, 0) << slurp(dir + "/bridge.log");
  EXPECT_EQ(wait_code(fill11), 0) << slurp(dir + "/fill11.log");
  EXPECT_EQ(wait_code(cav0), 0) << slurp(dir + "/cav0_again.log");
  ASSERT_EQ(bridge_rc, 0);

  // The run went on to its last step, every step recorded.
  const auto summary = read_json(bdir + "/summary.json");
  EXPECT_EQ(summary["steps"], kSteps);
  std::map<int, std::set<std::string>> not_ready;
  for (const auto& line : read_jsonl(bdir + "/connectivity.jsonl"))
    for (const auto& a : line["not_ready"]) not_ready[line["step"].get<int>()].insert(a);
  EXPECT_EQ(read_jsonl(bdir + "/connectivity.jsonl").size(), std::size_t(kSteps));
  const auto perceived = by_key(bdir + "/perception.jsonl");
  auto scored = [&](int from, int to) {
    int n = 0;
    for (int s = from; s <= to; ++s) n += perceived.count({s, "cav0"}) ? 1 : 0;
    return n;
  };
  // Cut off: cav0 not ready (recorded, not waited for) from a few steps after the cut
  // (what was in flight) until the heal; fill11, on the bridge's host, always ready.
  int cut_off = 0;
  for (int s = cut + 3; s <= healed; ++s) cut_off += not_ready[s].count("cav0");
  EXPECT_GE(cut_off, healed - cut - 3) << "cav0 cut off was not recorded as not ready";
  for (const auto& [s, agents] : not_ready) EXPECT_EQ(agents.count("fill11"), 0u) << s;
  // Lossy and slow link: reliable DDS retransmits, so cav0 still answers most steps.
  EXPECT_GE(scored(19, cut), (cut - 19) * 2 / 3) << "steps 19 to the cut";
  // After the heal cav0's agent answers again (DDS reconnects within a few steps), and
  // the restarted agent rejoins at the current step: the run's last steps are scored,
  // and it ran only the newest worlds, skipping the backlog in the world history.
  EXPECT_GE(scored(healed + 1, killed), 3) << "cav0 did not come back after the heal";
  EXPECT_EQ(scored(kSteps - 7, kSteps), 8) << "the restarted cav0 did not rejoin";
  const auto again = read_json(dir + "/cav0_again/summary.json");
  EXPECT_EQ(again["last_step"].get<int>(), kSteps);
  EXPECT_LE(again["steps"].get<int>(), kSteps - restarted) << "the restarted agent ran old steps";

  // fill11 heard cav0's features before the cut and after the restart, and its timings
  // record the messages that did not arrive while cav0 was cut off.
  int arrived_before = 0, arrived_after = 0, missing_cut = 0;
  for (const auto& t : read_jsonl(dir + "/fill11/timings.jsonl")) {
    const int s = t["step"].get<int>();
    const int expected = t.value("partner_msgs_expected", 0);
    const int arrived = t.value("partner_msgs_arrived", 0);
    if (s >= 19 && s <= 24) arrived_before += arrived;
    if (s >= kSteps - 7) arrived_after += arrived;
    if (s >= cut + 3 && s <= healed) missing_cut += expected - arrived;
  }
  EXPECT_GE(arrived_before, 5);
  EXPECT_GE(arrived_after, 5) << "features did not cross again after the restart";
  EXPECT_GT(missing_cut, 0) << "fill11 did not notice cav0's missing messages";
}

}  // namespace
}  // namespace coopsim::jobs
