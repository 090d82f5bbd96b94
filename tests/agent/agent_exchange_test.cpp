// Two agents on two DDS participants (one domain, loopback): the receiver's fused
// output equals CoreModel::fuse on the same messages computed in-process, and differs
// from its single-agent output (the partner's features really were used).
#include <gtest/gtest.h>

#include <cmath>

#include "coopsim/agent/agent_runtime.hpp"
#include "coopsim/comm/participant.hpp"

namespace coopsim::agent {
namespace {

// Ground around the sensor plus a few car-sized blobs (sensor frame, lidar 1.9 m up).
PointCloud scene_cloud(double shift_m) {
  PointCloud c;
  for (int i = -40; i <= 40; ++i)
    for (int j = -40; j <= 40; ++j)
      c.push_back(1.1f * i, 1.1f * j, -1.9f, 0.5f, SemanticLabel::kRoad, kNoInstance, 0);
  const double cars[][2] = {{12.0, 0.0}, {-8.0, 3.5}, {25.0, -3.5}, {5.0 + shift_m, 7.0}};
  for (const auto& car : cars)
    for (int a = 0; a < 20; ++a)
      for (int b = 0; b < 8; ++b)
        for (int h = 0; h < 6; ++h)
          c.push_back(static_cast<float>(car[0] - 2.0 + 0.2 * a),
                      static_cast<float>(car[1] - 0.8 + 0.2 * b),
                      static_cast<float>(-1.8 + 0.25 * h), 0.5f, SemanticLabel::kVehicle, 1, 0);
  return c;
}

Pose pose(double x, double y, double yaw) {
  Pose p;
  p.x_m = x;
  p.y_m = y;
  p.z_m = 1.9;
  p.yaw_rad = yaw;
  return p;
}

// Every method that sends features: core and the paper's other baselines, whose messages
// (Where2comm's confidence-selected cells included) must round-trip the same way.
class AgentExchange : public ::testing::TestWithParam<core_model::Method> {};
INSTANTIATE_TEST_SUITE_P(FeatureMethods, AgentExchange,
                         ::testing::Values(core_model::Method::kCore, core_model::Method::kFCooper,
                                           core_model::Method::kAttFuse,
                                           core_model::Method::kV2VNet,
                                           core_model::Method::kDiscoNet,
                                           core_model::Method::kWhere2comm),
                         [](const ::testing::TestParamInfo<core_model::Method>& info) {
                           return core_model::method_name(info.param);
                         });

TEST_P(AgentExchange, FusedOverDdsEqualsInProcessFuse) {
  AgentContext ctx;
  ctx.model.method = GetParam();
  // Where2comm at threshold 0 sends every valid cell (an untrained head's confidence is
  // the focal prior, ~0.01, right at the default threshold).
  ctx.model.compression.confidence_threshold = 0.0;
  ctx.mask_grid = BevGrid::square(100.0, 256);
  ctx.gather_timeout_ms = 5000;
  // The model is untrained (seeded random init): with the shipped 0.25 threshold it may
  // keep no box and one seg class everywhere, and then fused == solo proves nothing.
  // A zero threshold keeps the top boxes, whose scores depend on the fused features.
  ctx.model.detection.score_threshold = 0.0;
  comm::ParticipantConfig pc;
  pc.domain_id = 210;
  pc.domain_tag = "coopsim-agent-tests-exchange-" + core_model::method_name(GetParam());
  comm::Participant pa(pc), pb(pc);
  CavAgent a("cav0", 0, pa, ctx), b("cav1", 1, pb, ctx);
  ASSERT_TRUE(a.wait_for_readers(2, 10000));  // its own inbox and b's
  ASSERT_TRUE(b.wait_for_readers(2, 10000));

  const PointCloud ca = scene_cloud(0.0), cb = scene_cloud(3.0);
  AgentStepInput ia, ib;
  ia.step = ib.step = 1;
  ia.sensor_pose = pose(100.0, 50.0, 0.0);
  ib.sensor_pose = pose(110.0, 54.0, 0.4);
  ia.cloud = &ca;
  ib.cloud = &cb;
  ia.cavs = ib.cavs = {"cav0", "cav1"};
  a.publish(ia);
  b.publish(ib);
  const AgentStepResult rb = b.collaborate(ib);
  ASSERT_EQ(rb.partners_used, std::vector<std::string>{"cav0"});
  ASSERT_EQ(rb.links.size(), 1u);
  EXPECT_EQ(rb.links[0].outcome, comm::LinkOutcome::delivered);
  EXPECT_NEAR(rb.links[0].distance_m, std::hypot(10.0, 4.0), 1e-9);

  core_model::CoreModel m(ctx.model);
  const core_model::Encoded ea = m.encode(ca, ia.sensor_pose, 0, 1);
  const core_model::Encoded eb = m.encode(cb, ib.sensor_pose, 1, 1);
  ASSERT_GT(ea.message.points(), 0u);
  const core_model::Perception fused = m.fuse(eb, {ea.message}, &ctx.mask_grid);
  const core_model::Perception solo = m.fuse(eb, {}, &ctx.mask_grid);
  ASSERT_EQ(rb.seg_labels.size(), fused.seg_labels.size());
  EXPECT_EQ(rb.seg_labels, fused.seg_labels);
  ASSERT_EQ(rb.boxes.size(), fused.boxes.size());
  for (size_t i = 0; i < fused.boxes.size(); ++i) {
    EXPECT_DOUBLE_EQ(rb.boxes[i].x_m, fused.boxes[i].x_m);
    EXPECT_DOUBLE_EQ(rb.boxes[i].y_m, fused.boxes[i].y_m);
    EXPECT_DOUBLE_EQ(rb.boxes[i].yaw_rad, fused.boxes[i].yaw_rad);
    EXPECT_DOUBLE_EQ(rb.boxes[i].score, fused.boxes[i].score);
  }
  bool differs = solo.seg_labels != fused.seg_labels || solo.boxes.size() != fused.boxes.size();
  for (size_t i = 0; !differs && i < fused.boxes.size(); ++i)
    differs = solo.boxes[i].score != fused.boxes[i].score;
  EXPECT_TRUE(differs) << "fusing the partner changed nothing: the comparison proves little";
}

}  // namespace
}  // namespace coopsim::agent
