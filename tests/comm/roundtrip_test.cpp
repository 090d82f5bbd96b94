// Real Cyclone DDS on loopback: every topic round-trips between two participants and
// the received struct equals the sent one field by field.
#include <gtest/gtest.h>

#include <chrono>

#include "coopsim/comm/endpoint.hpp"
#include "coopsim/common/error.hpp"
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

}  // namespace

TEST(CommRoundTrip, FeaturesSmallAndLarge) {
  Participant a(domain(101)), b(domain(101));
  for (uint32_t cells : {0u, 3u, 3000u}) {  // 3000 cells x 16 ch fp16 = 96 KB + 12 KB indices
    const FeatureMsg sent = make_features("cav_7", 42, cells);
    const FeatureMsg got = round_trip(a, b, sent);
    expect_features_eq(got, sent);
  }
}

TEST(CommRoundTrip, World) {
  Participant a(domain(102)), b(domain(102));
  WorldMsg sent;
  sent.step = 77;
  sent.sim_time_s = 7.7;
  sent.vehicles.push_back({"veh_0", "passenger", {1, 2, 3, 0.5, 0.01}, 13.9, 4.5, 1.8, 1.5, true});
  sent.vehicles.push_back({"bus_12", "bus", {-100.25, 40, 0, -3.0, 0}, 8.0, 12, 2.5, 3.2, false});
  sent.scenario = "urban_grid";
  sent.method = "fcooper";
  sent.seed = 1234567890123ull;
  const WorldMsg got = round_trip(a, b, sent);
  EXPECT_EQ(got.scenario, "urban_grid");
  EXPECT_EQ(got.method, "fcooper");
  EXPECT_EQ(got.seed, 1234567890123ull);
  EXPECT_EQ(got.step, 77);
  EXPECT_EQ(got.sim_time_s, 7.7);
  ASSERT_EQ(got.vehicles.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const auto &g = got.vehicles[i], &s = sent.vehicles[i];
    EXPECT_EQ(g.id, s.id);
    EXPECT_EQ(g.type, s.type);
    expect_pose_eq(g.pose, s.pose);
    EXPECT_EQ(g.speed_mps, s.speed_mps);
    EXPECT_EQ(g.length_m, s.length_m);
    EXPECT_EQ(g.width_m, s.width_m);
    EXPECT_EQ(g.height_m, s.height_m);
    EXPECT_EQ(g.is_cav, s.is_cav);
  }
}

TEST(CommRoundTrip, PerceptionControlReady) {
  Participant a(domain(103)), b(domain(103));
  PerceptionMsg p;
  p.agent = "cav_1";
  p.step = 9;
  p.boxes = {{1, 2, 0.8f, 4.5f, 1.8f, 1.5f, 0.3f, 0.9f},
             {-5, 6, 0.7f, 3.9f, 1.6f, 1.56f, -1, 0.26f}};
  p.segmentation = {{0, 2, 3, {1, 2, 3}}, {2, 256, 256, {65536}}};
  p.partners_used = {"cav_2", "cav_5"};
  p.bytes_in = 123456789012ull;
  p.bytes_out = 42;
  p.timings = {{"lidar", 3.5}, {"encoder", 20.25}};
  p.sensor_pose = {10.5, -3, 1.9, 0.25, 0};
  p.visible_ids = {"veh_3", "cav_2"};
  const PerceptionMsg g = round_trip(a, b, p);
  expect_pose_eq(g.sensor_pose, p.sensor_pose);
  EXPECT_EQ(g.visible_ids, p.visible_ids);
  EXPECT_EQ(g.agent, p.agent);
  EXPECT_EQ(g.step, p.step);
  ASSERT_EQ(g.boxes.size(), 2u);
  for (size_t i = 0; i < 2; ++i) expect_box_eq(g.boxes[i], p.boxes[i]);
  ASSERT_EQ(g.segmentation.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(g.segmentation[i].class_id, p.segmentation[i].class_id);
    EXPECT_EQ(g.segmentation[i].rows, p.segmentation[i].rows);
    EXPECT_EQ(g.segmentation[i].cols, p.segmentation[i].cols);
    EXPECT_EQ(g.segmentation[i].runs, p.segmentation[i].runs);
  }
  EXPECT_EQ(g.partners_used, p.partners_used);
  EXPECT_EQ(g.bytes_in, p.bytes_in);
  EXPECT_EQ(g.bytes_out, p.bytes_out);
  ASSERT_EQ(g.timings.size(), 2u);
  EXPECT_EQ(g.timings[1].stage, "encoder");
  EXPECT_EQ(g.timings[1].ms, 20.25);

  const ControlMsg c = round_trip(a, b, ControlMsg{"cav_1", 10, 12.5});
  EXPECT_EQ(c.agent, "cav_1");
  EXPECT_EQ(c.step, 10);
  EXPECT_EQ(c.speed_mps, 12.5);
  const ReadyMsg r = round_trip(a, b, ReadyMsg{"cav_3", 11});
  EXPECT_EQ(r.agent, "cav_3");
  EXPECT_EQ(r.step, 11);
}

TEST(CommRoundTrip, PointsAndBoxes) {
  Participant a(domain(104)), b(domain(104));
  PointsMsg pts;
  pts.agent = "cav_4";
  pts.step = 5;
  pts.pose = {3, 4, 1.9, 0.1, 0};
  for (int i = 0; i < 20000; ++i) {  // 240 KB of coordinates
    pts.x_m.push_back(0.01f * i);
    pts.y_m.push_back(-0.02f * i);
    pts.z_m.push_back(1.0f + i % 7);
  }
  const PointsMsg g = round_trip(a, b, pts);
  EXPECT_EQ(g.agent, pts.agent);
  EXPECT_EQ(g.step, pts.step);
  expect_pose_eq(g.pose, pts.pose);
  EXPECT_EQ(g.x_m, pts.x_m);
  EXPECT_EQ(g.y_m, pts.y_m);
  EXPECT_EQ(g.z_m, pts.z_m);

  BoxesMsg bx{"cav_4", 6, {1, 1, 0, 0.2, 0}, {{1, 2, 3, 4, 5, 6, 0.5f, 0.75f}}};
  const BoxesMsg gb = round_trip(a, b, bx);
  EXPECT_EQ(gb.agent, bx.agent);
  EXPECT_EQ(gb.step, 6);
  expect_pose_eq(gb.pose, bx.pose);
  ASSERT_EQ(gb.boxes.size(), 1u);
  expect_box_eq(gb.boxes[0], bx.boxes[0]);
}

TEST(CommRoundTrip, TopicNamesAreTheInterface) {
  EXPECT_STREQ(topic_spec(Topic::world).name, "coopsim_world");
  EXPECT_STREQ(topic_spec(Topic::features).name, "coopsim_features");
  EXPECT_STREQ(topic_spec(Topic::perception).name, "coopsim_perception");
  EXPECT_STREQ(topic_spec(Topic::control).name, "coopsim_control");
  EXPECT_STREQ(topic_spec(Topic::ready).name, "coopsim_ready");
  EXPECT_STREQ(topic_spec(Topic::points).name, "coopsim_points");
  EXPECT_STREQ(topic_spec(Topic::boxes).name, "coopsim_boxes");
  for (const auto& t : kTopics) EXPECT_EQ(t.qos.reliability, Reliability::reliable) << t.name;
}

TEST(CommRoundTrip, LateJoinerGetsTheLatestWorlds) {
  // coopsim_world is TRANSIENT_LOCAL keep-last 8: a reader created after the writes
  // still receives the last 8 steps, oldest first.
  Participant a(domain(108)), b(domain(108));
  Writer<WorldMsg> writer(a);
  for (int64_t s = 1; s <= 10; ++s) {
    WorldMsg w;
    w.step = s;
    w.sim_time_s = 0.1 * s;
    writer.write(w);
  }
  Reader<WorldMsg> late(b);
  std::vector<WorldMsg> got;
  const auto deadline = Clock::now() + 5s;
  while (got.size() < 8 && Clock::now() < deadline) {
    late.wait(100ms);
    late.take_all(got);
  }
  ASSERT_EQ(got.size(), 8u);
  for (size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i].step, int64_t(i) + 3);
}

TEST(CommRoundTrip, OversizedWriteIsAnError) {
  Participant a(domain(109));
  Writer<ControlMsg> w(a);
  ControlMsg m{std::string(5000, 'x'), 1, 1.0};  // over coopsim_control's 4 KiB
  EXPECT_THROW(w.write(m), coopsim::Error);
}
