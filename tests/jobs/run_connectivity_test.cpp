// The connectivity model through the running system: range, loss, latency, byte budget
// (both policies) and outages change who hears whom in connectivity.jsonl and what the
// agents fused (perception.jsonl partners_used), exactly as configured.
#include <gtest/gtest.h>

#include "coopsim/jobs/run.hpp"
#include "run_test_util.hpp"

namespace coopsim::jobs {
namespace {
using namespace testing;

// Every perception line's partners are exactly the senders delivered to that receiver.
void expect_partners_match_links(const std::string& dir) {
  std::map<std::pair<int, std::string>, std::set<std::string>> delivered;
  for (const auto& line : read_jsonl(dir + "/connectivity.jsonl"))
    for (const auto& l : line["links"])
      if (l["outcome"] == "delivered")
        delivered[{line["step"].get<int>(), l["receiver"].get<std::string>()}].insert(
            l["sender"].get<std::string>());
  for (const auto& p : read_jsonl(dir + "/perception.jsonl")) {
    const auto used = p["partners_used"].get<std::set<std::string>>();
    EXPECT_EQ(used, (delivered[{p["step"].get<int>(), p["agent"].get<std::string>()}]))
        << "step " << p["step"];
  }
}

TEST(RunConnectivity, DefaultRangeDeliversExactlyTheLinksWithin70m) {
  RunConfig c = small_run("range70", 190);
  const auto s = run_embedded(c);
  EXPECT_EQ(s["steps"], 24);
  int links = 0;
  for (const auto& line : read_jsonl(c.out_dir + "/connectivity.jsonl"))
    for (const auto& l : line["links"]) {
      ++links;
      const bool in_range = l["distance_m"].get<double>() <= 70.0;
      EXPECT_EQ(l["outcome"], in_range ? "delivered" : "out_of_range");
      EXPECT_EQ(l["capture_step"], line["step"]);  // no latency configured
    }
  EXPECT_GT(links, 0) << "the two CAVs never coexisted: the test proves nothing";
  expect_partners_match_links(c.out_dir);
  // CORE sends K x R = 0.81 of the cells its lidar saw: a fraction of the grid below 0.81.
  EXPECT_GT(s["messages"]["sent_ratio_mean"].get<double>(), 0.0);
  EXPECT_LT(s["messages"]["sent_ratio_mean"].get<double>(), 0.81);
}

TEST(RunConnectivity, TheDefaultScenariosCavsCooperateMostOfTheTime) {
  // The README's main job: urban_grid as committed, its 5 CAVs (a convoy), the
  // manifest's 70 m range, 150 steps. The figures asked of it: >= 2 partners used per
  // CAV-step and >= half of all links delivered. Who hears whom does not depend on the
  // method or the lidar, so the test runs `late` on a sparse lidar to stay fast.
  RunConfig c;
  c.out_dir = fresh_dir("default_cooperation");
  c.scenario = urban_grid();
  c.steps = 150;
  c.method = "late";
  c.lidar_preset = "vlp32";
  c.azimuth_steps = 180;
  c.png_frames = 0;
  c.progress = false;
  const auto s = run_embedded(c);
  const auto& m = s["messages"];
  EXPECT_GE(m["partners_used_mean"].get<double>(), 2.0) << m.dump();
  EXPECT_GE(m["links_delivered_fraction"].get<double>(), 0.5) << m.dump();
  const auto n = outcomes(c.out_dir);
  int links = 0;
  for (const auto& [outcome, count] : n) links += count;
  EXPECT_EQ(m["links"].get<int>(), links);
  EXPECT_DOUBLE_EQ(m["links_delivered_fraction"].get<double>(),
                   static_cast<double>(n.count("delivered") ? n.at("delivered") : 0) / links);
  expect_partners_match_links(c.out_dir);
}

TEST(RunConnectivity, ZeroRangeAndFullLossSilenceEveryLink) {
  RunConfig c = small_run("range0", 191);
  c.comm_range_m = 0.0;
  run_embedded(c);
  auto n = outcomes(c.out_dir);
  EXPECT_GT(n["out_of_range"], 0);
  EXPECT_EQ(n["delivered"], 0);
  expect_partners_match_links(c.out_dir);

  RunConfig l = small_run("loss1", 192);
  l.loss_p = 1.0;
  run_embedded(l);
  n = outcomes(l.out_dir);
  EXPECT_EQ(n["delivered"], 0);
  EXPECT_GT(n["lost"] + n["out_of_range"], 0);
  EXPECT_GT(n["lost"], 0);
}

TEST(RunConnectivity, LatencyDeliversFeaturesCapturedTwoStepsEarlier) {
  RunConfig c = small_run("latency2", 193);
  c.latency_steps = 2;
  run_embedded(c);
  int links = 0;
  for (const auto& line : read_jsonl(c.out_dir + "/connectivity.jsonl"))
    for (const auto& l : line["links"]) {
      ++links;
      EXPECT_EQ(l["capture_step"].get<int>(), line["step"].get<int>() - 2);
    }
  EXPECT_GT(links, 0);
  expect_partners_match_links(c.out_dir);
}

TEST(RunConnectivity, BudgetDropsOrThinsToFit) {
  // A CORE message is a 2,048 B cell bitmask + ~190 B of header + 16 B per cell sent
  // (int8 x 16 channels): 3000 B holds ~47 cells, fewer than the CAVs' lidars fill.
  const std::uint64_t budget = 3000;
  RunConfig d = small_run("budget_drop", 194);
  d.budget_bytes = budget;
  d.budget_policy = "drop";
  const auto sd = run_embedded(d);
  auto n = outcomes(d.out_dir);
  EXPECT_GT(n["over_budget"], 0);
  EXPECT_EQ(n["delivered"], 0);

  RunConfig r = small_run("budget_ratio", 195);
  r.budget_bytes = budget;
  r.budget_policy = "lower_ratio";
  const auto s = run_embedded(r);
  n = outcomes(r.out_dir);
  EXPECT_EQ(n["over_budget"], 0);
  EXPECT_GT(n["delivered"] + n["out_of_range"], 0);
  for (const auto& p : read_jsonl(r.out_dir + "/perception.jsonl"))
    EXPECT_LE(p["bytes_out"].get<std::uint64_t>(), budget);
  EXPECT_GT(s["messages"]["thinned_to_budget"].get<int>(), 0);
  EXPECT_LT(s["messages"]["sent_ratio_mean"].get<double>(),
            sd["messages"]["sent_ratio_mean"].get<double>());  // thinned below the full ratio
}

TEST(RunConnectivity, ScheduledOutageSilencesItsWindow) {
  // Every CAV offline for steps [0, 21): the pair meets at step 18.
  RunConfig c = small_run("outage", 196, 24,
                          "{range_m: 1000, outages: [{cav: '*', begin_step: 0, end_step: 21}]}");
  run_embedded(c);
  int before = 0, after = 0;
  for (const auto& line : read_jsonl(c.out_dir + "/connectivity.jsonl"))
    for (const auto& l : line["links"]) {
      if (line["step"].get<int>() < 21) {
        EXPECT_EQ(l["outcome"], "outage");
        ++before;
      } else {
        EXPECT_EQ(l["outcome"], "delivered");
        ++after;
      }
    }
  EXPECT_GT(before, 0);
  EXPECT_GT(after, 0);
  expect_partners_match_links(c.out_dir);
}

}  // namespace
}  // namespace coopsim::jobs
