// The server's DDS adapter over real Cyclone participants on loopback: worlds and
// perceptions published on a domain become stored, scored runs; a malformed sample is
// dropped and counted (the step is then scored at its deadline without it); a new
// world stream (steps restarting, another seed) is a new run; idle runs are finished.
//
// Known answer: two CAVs, one other vehicle veh_1. cav_a's lidar hit veh_1 and it
// reports veh_1's exact box (score 0.9); cav_b reports nothing. Each step has 2 visible
// GT boxes (veh_1 in both CAVs' frames; the CAVs see no point of each other, so they
// are invisible GT) and 1 TP, all at one score: AP = TP / GT at both thresholds.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "coopsim/comm/endpoint.hpp"
#include "coopsim/server/dds_ingest.hpp"
#include "coopsim/server/run_store.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::server {
namespace {
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// Domains 160-169 belong to tests/server (comm 101-122, agent 190-229).
comm::ParticipantConfig dds_config() {
  comm::ParticipantConfig c;
  c.domain_id = 160;
  c.domain_tag = "coopsim-server-tests-dds-ingest";
  return c;
}

comm::WorldMsg world(std::int64_t step, std::uint64_t seed) {
  comm::WorldMsg w;
  w.step = step;
  w.sim_time_s = 0.1 * step;
  w.scenario = "synthetic";
  w.method = "core";
  w.seed = seed;
  w.vehicles = {{"cav_a", "car", {0, 0, 0, 0, 0}, 10, 4.5, 1.8, 1.5, true},
                {"cav_b", "car", {30, 0, 0, 3.14159, 0}, 10, 4.5, 1.8, 1.5, true},
                {"veh_1", "car", {10, 3, 0, 0.2, 0}, 10, 4.5, 1.8, 1.5, false}};
  return w;
}

comm::PerceptionMsg perception(const std::string& agent, std::int64_t step) {
  comm::PerceptionMsg p;
  p.agent = agent;
  p.step = step;
  p.bytes_out = 1000;
  if (agent == "cav_a") {
    p.sensor_pose = {0, 0, 1.9, 0, 0};
    p.visible_ids = {"veh_1"};
    // veh_1 in cav_a's sensor frame: centre z = 0 + 1.5 / 2 - 1.9.
    p.boxes = {{10.0f, 3.0f, -1.15f, 4.5f, 1.8f, 1.5f, 0.2f, 0.9f}};
  } else {
    p.sensor_pose = {30, 0, 1.9, 3.14159, 0};
  }
  return p;
}

std::vector<RunInfo> wait_runs_done(const std::string& db, std::size_t n) {
  const auto deadline = Clock::now() + 20s;
  std::vector<RunInfo> runs;
  while (Clock::now() < deadline) {
    runs = RunStore(db).runs();
    std::size_t done = 0;
    for (const auto& r : runs) done += r.status == "done" ? 1 : 0;
    if (runs.size() == n && done == n) break;
    std::this_thread::sleep_for(50ms);
  }
  return runs;
}

BucketMetrics all_row(const std::string& db, std::int64_t id) {
  for (const BucketMetrics& b : RunStore(db).buckets(id))
    if (b.key.dimension == "all") return b;
  return {};
}

TEST(DdsIngest, WireStepsBecomeScoredRunsAndMalformedSamplesAreDropped) {
  test_support::TempDir dir;
  const std::string db = dir / "runs.db";
  LiveRuns runs(db, 1);
  DdsIngestOptions o;
  o.dds = dds_config();
  o.step_deadline_ms = 400;
  o.run_idle_s = 1.0;
  DdsIngest ingest(runs, o);
  ingest.start();

  comm::Participant pub(dds_config());
  comm::Writer<comm::WorldMsg> world_out(pub);
  comm::Writer<comm::PerceptionMsg> perception_out(pub);
  ASSERT_TRUE(world_out.wait_for_readers(1, 10000ms));
  ASSERT_TRUE(perception_out.wait_for_readers(1, 10000ms));

  // Run 1: ten steps; cav_b's perception of step 3 is malformed (NaN box).
  for (std::int64_t s = 0; s < 10; ++s) {
    world_out.write(world(s, 1));
    std::this_thread::sleep_for(5ms);  // as in a run: the agents answer the world
    perception_out.write(perception("cav_a", s));
    comm::PerceptionMsg b = perception("cav_b", s);
    if (s == 3) b.boxes = {{std::numeric_limits<float>::quiet_NaN(), 0, 0, 4, 2, 1.5, 0, 0.5f}};
    perception_out.write(b);
    std::this_thread::sleep_for(30ms);
  }
  std::this_thread::sleep_for(800ms);  // step 3 waits for its deadline, then run 1 ends
  // Run 2: the steps restart (a new bridge run) with another seed.
  for (std::int64_t s = 0; s < 3; ++s) {
    world_out.write(world(s, 2));
    std::this_thread::sleep_for(5ms);
    perception_out.write(perception("cav_a", s));
    perception_out.write(perception("cav_b", s));
    std::this_thread::sleep_for(30ms);
  }

  const std::vector<RunInfo> stored = wait_runs_done(db, 2);
  ASSERT_EQ(stored.size(), 2u);
  const RunInfo& first = stored[1];  // newest first
  const RunInfo& second = stored[0];
  EXPECT_EQ(first.scenario, "synthetic");
  EXPECT_EQ(first.method, "core");
  EXPECT_NE(first.config_json.find("\"seed\":1"), std::string::npos) << first.config_json;
  EXPECT_NE(second.config_json.find("\"seed\":2"), std::string::npos) << second.config_json;
  EXPECT_EQ(first.steps, 10);
  EXPECT_EQ(second.steps, 3);

  // Run 1: veh_1 is a visible target of cav_a's scene only (its own lidar hit it; cav_b
  // used no partner and saw nothing: the scene rule), 10 GT over 19 CAV-steps, 10 TP.
  const BucketMetrics r1 = all_row(db, first.id);
  EXPECT_EQ(r1.num_gt, 10u);
  EXPECT_EQ(r1.cav_steps, 19u);
  EXPECT_NEAR(r1.ap70, 1.0, 1e-12);
  EXPECT_NEAR(r1.ap50, 1.0, 1e-12);
  const BucketMetrics r2 = all_row(db, second.id);
  EXPECT_EQ(r2.num_gt, 3u);
  EXPECT_NEAR(r2.ap70, 1.0, 1e-12);

  ingest.stop();
  const DdsIngestStats st = ingest.stats();
  EXPECT_EQ(st.runs, 2u);
  EXPECT_EQ(st.steps, 13u);
  EXPECT_EQ(st.worlds, 13u);
  EXPECT_EQ(st.perceptions, 25u);
  EXPECT_EQ(st.perception_drops.non_finite, 1u);
  EXPECT_EQ(st.perception_drops.total(), 1u);
  EXPECT_EQ(st.run_id, -1);
}

TEST(DdsIngest, AssembleStepPutsGroundTruthInTheSensorFrame) {
  const comm::WorldMsg w = world(5, 1);
  comm::PerceptionMsg b = perception("cav_b", 5);
  b.partners_used = {"cav_a"};  // cav_b fused cav_a: what cav_a saw is in cav_b's scene
  const StepRecord r = assemble_step(w, {b, perception("cav_a", 5)});
  ASSERT_EQ(r.cavs.size(), 2u);
  EXPECT_EQ(r.cavs[0].cav_id, "cav_a");  // agent-id order, as the embedded scorer adds frames
  ASSERT_EQ(r.cavs[1].gt.size(), 2u);
  // veh_1 seen from cav_b (at x 30 facing west): 20 m ahead, 3 m to the right.
  const GtBox& g = r.cavs[1].gt[1];
  EXPECT_NEAR(g.box.x_m, 20.0, 1e-4);
  EXPECT_NEAR(g.box.y_m, -3.0, 1e-4);
  EXPECT_TRUE(g.visible);                 // cav_a's lidar hit it and cav_b used cav_a
  EXPECT_FALSE(r.cavs[1].gt[0].visible);  // cav_a itself: nobody reported it
  // Without the partner, veh_1 is not a target of cav_b's scene (only cav_a saw it).
  const StepRecord alone = assemble_step(w, {perception("cav_b", 5), perception("cav_a", 5)});
  EXPECT_FALSE(alone.cavs[1].gt[1].visible);
  EXPECT_EQ(r.cavs[0].sent.size(), 1u);
  EXPECT_EQ(r.cavs[0].sent[0].bytes, 1000u);
}

}  // namespace
}  // namespace coopsim::server
