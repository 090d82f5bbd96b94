// Writer -> reader on a synthetic dataset: everything comes back (positions and
// clouds bit-exact; angles and speeds through degrees and km/h within 1e-12).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "coopsim/common/error.hpp"
#include "coopsim/dataset/bev_masks.hpp"
#include "coopsim/dataset/dataset_reader.hpp"
#include "coopsim/dataset/dataset_writer.hpp"
#include "coopsim/dataset/layout.hpp"
#include "coopsim/test_support/synthetic_dataset.hpp"
#include "coopsim/test_support/temp_dir.hpp"

using namespace coopsim;
using namespace coopsim::dataset;

TEST(DatasetRoundTrip, ListsAndReadsBackEverything) {
  test_support::TempDir dir;
  SyntheticSpec spec;
  spec.num_cavs = 3;
  spec.num_frames = 4;
  const auto written = write_synthetic_dataset(dir.str(), spec);
  ASSERT_EQ(written.size(), 12u);

  DatasetReader reader(dir.str());
  EXPECT_EQ(reader.splits(), std::vector<std::string>{"test"});
  EXPECT_EQ(reader.scenarios("test"), std::vector<std::string>{"synthetic"});
  EXPECT_EQ(reader.cavs("test", "synthetic"), (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(reader.frames("test", "synthetic", 2), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(reader.incomplete_frames("test", "synthetic", 2).empty());

  const ScenarioProtocol p = reader.protocol("test", "synthetic");
  EXPECT_EQ(p.scenario, "synthetic");
  EXPECT_EQ(p.seed, spec.seed);
  EXPECT_EQ(p.mask_grid.cols(), 64);
  EXPECT_DOUBLE_EQ(p.mask_grid.cell_m, 100.0 / 64);

  const ManifestInfo m = read_manifest(dir.str());
  EXPECT_EQ(m.seeds, std::vector<std::uint64_t>{spec.seed});
  EXPECT_EQ(nlohmann::json::parse(m.config_json)["synthetic"]["num_frames"], 4);

  for (const auto& sf : written) {
    const FrameRecord& w = sf.record;
    const FrameRecord r = reader.load_frame("test", "synthetic", w.cav_id, w.frame);
    EXPECT_EQ(r.cav_sumo_id, w.cav_sumo_id);
    EXPECT_EQ(r.lidar_pose.x_m, w.lidar_pose.x_m);
    EXPECT_EQ(r.lidar_pose.z_m, w.lidar_pose.z_m);
    EXPECT_NEAR(r.lidar_pose.yaw_rad, w.lidar_pose.yaw_rad, 1e-12);
    EXPECT_EQ(r.ego_pose.y_m, w.ego_pose.y_m);
    EXPECT_NEAR(r.ego_speed_mps, w.ego_speed_mps, 1e-12);
    EXPECT_EQ(r.time_s, w.time_s);
    ASSERT_EQ(r.objects.size(), w.objects.size());
    for (std::size_t i = 0; i < r.objects.size(); ++i) {
      const auto &a = r.objects[i], &b = w.objects[i];
      EXPECT_EQ(a.id, b.id);
      EXPECT_EQ(a.sumo_id, b.sumo_id);
      EXPECT_EQ(a.box.pose.x_m, b.box.pose.x_m);
      EXPECT_EQ(a.box.pose.y_m, b.box.pose.y_m);
      EXPECT_EQ(a.box.pose.z_m, b.box.pose.z_m);
      EXPECT_NEAR(a.box.pose.yaw_rad, b.box.pose.yaw_rad, 1e-12);
      EXPECT_EQ(a.box.length_m, b.box.length_m);
      EXPECT_EQ(a.box.width_m, b.box.width_m);
      EXPECT_EQ(a.box.height_m, b.box.height_m);
      EXPECT_NEAR(a.speed_mps, b.speed_mps, 1e-12);
      EXPECT_EQ(a.visible_points, b.visible_points);
    }
    EXPECT_EQ(r.cloud.x, w.cloud.x);
    EXPECT_EQ(r.cloud.z, w.cloud.z);
    EXPECT_EQ(r.cloud.label, w.cloud.label);
    EXPECT_EQ(r.cloud.instance, w.cloud.instance);
    EXPECT_EQ(r.cloud.ring, w.cloud.ring);
    const FrameMasks masks = reader.load_masks("test", "synthetic", w.cav_id, w.frame);
    EXPECT_EQ(masks.road.data, sf.masks.road.data);
    EXPECT_EQ(masks.lane.data, sf.masks.lane.data);
    EXPECT_EQ(masks.vehicle.data, sf.masks.vehicle.data);
  }
}

TEST(DatasetRoundTrip, SyntheticGroundTruthHasTheDocumentedValues) {
  SyntheticSpec spec;  // 2 CAVs, 5 vehicles
  const auto frames = make_synthetic_frames(spec);
  const FrameRecord& ego = frames[0].record;  // CAV 0, frame 0
  ASSERT_EQ(ego.cav_id, 0);
  // CAV 1 + 5 vehicles + hidden 900 + far 901.
  ASSERT_EQ(ego.objects.size(), 8u);
  std::map<std::int64_t, const ObjectRecord*> by_id;
  for (const auto& o : ego.objects) by_id[o.id] = &o;
  EXPECT_EQ(by_id.at(900)->visible_points, 0);  // no lidar point: invisible
  EXPECT_FALSE(by_id.at(900)->visible());
  EXPECT_EQ(by_id.at(100)->visible_points, 12);  // CAV 0's own 12 roof points
  EXPECT_EQ(by_id.at(1)->visible_points, 12);    // CAV 1, seen by CAV 0's lidar
  // Vehicle 104 is yawed 10 deg; in CAV 0's frame (yaw 0, at y = -1.75) its centre is
  // 3.5 m to the left, and the box centre is half its height above the ground.
  const BevBox b = to_ego_box(*by_id.at(104), ego.lidar_pose);
  EXPECT_NEAR(b.y_m, 3.5, 1e-12);
  EXPECT_NEAR(b.yaw_rad, deg_to_rad(10.0), 1e-12);
  EXPECT_NEAR(b.z_m, 0.75 - 1.9, 1e-12);
  // The road band |y| <= 3.5 m on a 100 m / 64 px grid: rows whose centre is inside.
  std::size_t rows_inside = 0;
  for (int row = 0; row < 64; ++row) {
    const double y_ego = -50.0 + (row + 0.5) * 100.0 / 64, y_world = y_ego - 1.75;
    rows_inside += std::abs(y_world) <= 3.5;
  }
  EXPECT_EQ(count_set(frames[0].masks.road), rows_inside * 64);
}

TEST(DatasetRoundTrip, FrameWithNoOtherVehiclesAndNegativeYaw) {
  test_support::TempDir dir;
  FrameRecord r;
  r.cav_id = 7;
  r.frame = 123456;
  r.lidar_pose.x_m = -3.25;
  r.lidar_pose.yaw_rad = -2.5;  // south-west: a negative coopsim yaw survives degrees
  r.cloud.push_back(1, 2, 3, 0.5f, SemanticLabel::kTerrain, kNoInstance, 5);
  DatasetWriter(dir.str()).write_frame("train", "s", r);
  const FrameRecord back = DatasetReader(dir.str()).load_frame("train", "s", 7, 123456);
  EXPECT_TRUE(back.objects.empty());
  EXPECT_EQ(back.lidar_pose.x_m, -3.25);
  EXPECT_NEAR(back.lidar_pose.yaw_rad, -2.5, 1e-12);
  EXPECT_EQ(back.cloud.label[0], static_cast<std::uint8_t>(SemanticLabel::kTerrain));
  EXPECT_TRUE(is_frame_complete(dir.str(), "train", "s", 7, 123456));
}
