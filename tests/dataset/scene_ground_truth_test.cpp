// The scene ground-truth rule (dataset/scene_ground_truth.hpp) on hand-built records.
#include "coopsim/dataset/scene_ground_truth.hpp"

#include <gtest/gtest.h>

#include <map>

#include "coopsim/common/error.hpp"

namespace coopsim::dataset {
namespace {

ObjectRecord vehicle(std::int64_t id, double x_m, double y_m, std::int64_t points) {
  ObjectRecord o;
  o.id = id;
  o.box.pose = {x_m, y_m, 0.0, 0.0};
  o.box.length_m = 4.0, o.box.width_m = 1.8, o.box.height_m = 1.5;
  o.visible_points = points;
  return o;
}

FrameRecord cav(std::int64_t id, double x_m, std::vector<ObjectRecord> objects) {
  FrameRecord r;
  r.cav_id = id;
  r.ego_pose = {x_m, 0.0, 0.0, 0.0};
  r.lidar_pose = {x_m, 0.0, 1.9, 0.0};
  r.objects = std::move(objects);
  return r;
}

std::map<std::int64_t, SceneTarget> by_id(const std::vector<SceneTarget>& v) {
  std::map<std::int64_t, SceneTarget> m;
  for (const auto& t : v) m[t.id] = t;
  return m;
}

// Ego 0 and partner 1 drive together; CAV 2 is a third CAV the ego does not use.
// Vehicle 10: seen by the ego. 11: seen by the partner only. 12: seen by CAV 2 only.
// 13: listed but hit by nobody.
struct ThreeCavFrame {
  FrameRecord ego = cav(0, 0.0,
                        {vehicle(1, 10, 0, 30), vehicle(2, 60, 0, 0), vehicle(10, 20, 3, 50),
                         vehicle(11, 30, -3, 0), vehicle(12, 40, 5, 0), vehicle(13, 25, 8, 0)});
  FrameRecord partner = cav(1, 10.0,
                            {vehicle(0, 0, 0, 40), vehicle(2, 60, 0, 0), vehicle(10, 20, 3, 20),
                             vehicle(11, 30, -3, 25), vehicle(12, 40, 5, 0)});
  FrameRecord third = cav(2, 60.0, {vehicle(0, 0, 0, 0), vehicle(12, 40, 5, 80)});
};

TEST(SceneGroundTruth, AVehicleSeenOnlyByAnUnusedCavIsNotAVisibleTarget) {
  const ThreeCavFrame f;
  const auto gt = by_id(scene_ground_truth(f.ego, {&f.partner}));
  EXPECT_EQ(gt.count(0), 0u) << "the ego is never its own target";
  EXPECT_TRUE(gt.at(10).visible);   // the ego's lidar
  EXPECT_TRUE(gt.at(11).visible);   // the used partner's lidar
  EXPECT_FALSE(gt.at(12).visible);  // only CAV 2 saw it, and the ego does not use CAV 2
  EXPECT_FALSE(gt.at(13).visible);
  EXPECT_TRUE(gt.at(1).visible);  // the partner vehicle itself, seen by the ego
  // With CAV 2 in the scene, vehicle 12 becomes a visible target.
  EXPECT_TRUE(by_id(scene_ground_truth(f.ego, {&f.partner, &f.third})).at(12).visible);
}

TEST(SceneGroundTruth, AloneTheEgoIsScoredOnWhatItsOwnLidarSaw) {
  const ThreeCavFrame f;
  const auto gt = by_id(scene_ground_truth(f.ego, {}));
  EXPECT_TRUE(gt.at(10).visible);
  EXPECT_FALSE(gt.at(11).visible);
  EXPECT_FALSE(gt.at(12).visible);
  // Boxes are in the ego's lidar frame: vehicle 10 at x = 20 in the world, ego at 0.
  EXPECT_NEAR(gt.at(10).box.x_m, 20.0, 1e-9);
  EXPECT_NEAR(gt.at(10).box.y_m, 3.0, 1e-9);
}

TEST(SceneGroundTruth, ANullPartnerRecordIsRefused) {
  const ThreeCavFrame f;
  EXPECT_THROW(scene_ground_truth(f.ego, {nullptr}), Error);
}

}  // namespace
}  // namespace coopsim::dataset
