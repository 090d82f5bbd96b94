// BEV masks on the tiny net with analytic cell counts. Grid: 100 m / 256 px, so
// cell_m = 0.390625 and cell centres at -50 + (k + 0.5) * 0.390625.
#include <gtest/gtest.h>

#include <cmath>

#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/seg_masks.hpp"

using namespace coopsim;
using namespace coopsim::sim_bridge;

namespace {

const std::string kData = std::string(COOPSIM_SOURCE_DIR) + "/tests/data/";
constexpr double kCell = 100.0 / 256.0;

// The analytic counts below are for a 100 m grid (the model's 102.4 m is the default).
SegConfig grid_100m() {
  SegConfig c;
  c.extent_m = 100.0;
  return c;
}

StaticWorld tiny() {
  return load_static_world(kData + "tiny.net.xml", {kData + "tiny.poly.xml"});
}

int cell_index(double ego_m) {
  return static_cast<int>(std::floor((ego_m + 50.0) / kCell));
}

}  // namespace

TEST(SegMasks, RoadMaskCountsAlongTheStraightRoad) {
  const StaticWorld w = tiny();
  Pose ego;
  ego.x_m = 50.0;
  const SegMasks m = render_seg_masks(w, ego, {}, grid_100m());
  ASSERT_EQ(m.road.grid.rows(), 256);
  // Rows whose centre y is in [-6.4, 3.2): r = 112..135, in every column (x 0..100).
  for (int c = 0; c < 256; ++c) {
    for (int r = 0; r < 256; ++r)
      EXPECT_EQ(m.road.at(r, c), (r >= 112 && r <= 135) ? 1 : 0) << r << "," << c;
  }
  EXPECT_EQ(m.road.count(), 256 * 24);
  EXPECT_EQ(m.vehicle.count(), 0);
}

TEST(SegMasks, RotatedEgoTurnsTheRoadIntoColumns) {
  const StaticWorld w = tiny();
  Pose ego;
  ego.x_m = 50.0;
  ego.yaw_rad = kPi / 2;  // facing north: world y becomes ego x
  const SegMasks m = render_seg_masks(w, ego, {}, grid_100m());
  EXPECT_EQ(m.road.count(), 256 * 24);
  for (int r = 0; r < 256; r += 17) {
    EXPECT_EQ(m.road.at(r, 111), 0);
    EXPECT_EQ(m.road.at(r, 112), 1);
    EXPECT_EQ(m.road.at(r, 135), 1);
    EXPECT_EQ(m.road.at(r, 136), 0);
  }
}

TEST(SegMasks, LaneMaskHasSolidAndDashedLines) {
  const StaticWorld w = tiny();
  Pose ego;
  ego.x_m = 50.0;
  const SegMasks m = render_seg_masks(w, ego, {}, grid_100m());
  auto row_hit = [&](double y_m, int col) {  // the line's cell or its neighbour
    const int r = cell_index(y_m);
    return m.lane.at(r, col) || m.lane.at(r - 1, col) || m.lane.at(r + 1, col);
  };
  for (int c = 2; c < 254; ++c) {
    EXPECT_TRUE(row_hit(-6.4, c)) << c;
    EXPECT_TRUE(row_hit(0.0, c)) << c;
    EXPECT_TRUE(row_hit(3.2, c)) << c;
  }
  // The dashed boundary at y = -3.2: paint where world x mod 9 < 3, gap mid-way.
  int painted = 0, gaps = 0;
  for (int c = 0; c < 256; ++c) {
    const double x_world = 50.0 + (-50.0 + (c + 0.5) * kCell);
    const double phase = std::fmod(x_world, 9.0);
    const int r = cell_index(-3.2);
    const bool hit = m.lane.at(r, c) || m.lane.at(r - 1, c);
    if (phase > 0.5 && phase < 2.5) {
      EXPECT_TRUE(hit) << "dash at x = " << x_world;
      ++painted;
    }
    if (phase > 4.0 && phase < 8.0) {
      EXPECT_FALSE(hit) << "gap at x = " << x_world;
      ++gaps;
    }
  }
  EXPECT_GT(painted, 40);
  EXPECT_GT(gaps, 80);
  // Nothing painted away from the five lines.
  for (int c = 0; c < 256; ++c) EXPECT_EQ(m.lane.at(cell_index(-10.0), c), 0);
}

TEST(SegMasks, VehicleBoxesAtKnownCells) {
  const StaticWorld w = tiny();
  Pose ego;
  ego.x_m = 50.0;
  VehicleBox v;
  v.pose.x_m = 60.0;  // ego x = 10
  v.pose.y_m = -4.8;
  v.length_m = 4.5;
  v.width_m = 1.8;
  SegMasks m = render_seg_masks(w, ego, {v}, grid_100m());
  // x in [7.75, 12.25): cols 148..158 (11); y in [-5.7, -3.9): rows 113..117 (5).
  EXPECT_EQ(m.vehicle.count(), 55);
  EXPECT_EQ(m.vehicle.at(115, 148), 1);
  EXPECT_EQ(m.vehicle.at(115, 147), 0);
  EXPECT_EQ(m.vehicle.at(115, 158), 1);
  EXPECT_EQ(m.vehicle.at(115, 159), 0);
  // The same box turned by 90 deg: 5 cols x 11 rows around the same centre.
  v.pose.yaw_rad = kPi / 2;
  m = render_seg_masks(w, ego, {v}, grid_100m());
  EXPECT_EQ(m.vehicle.count(), 55);
  EXPECT_EQ(m.vehicle.at(cell_index(-4.8), cell_index(10.0)), 1);
}

TEST(SegMasks, PngOrientationPutsPlusYUp) {
  const StaticWorld w = tiny();
  Pose ego;
  ego.x_m = 50.0;
  const SegMasks m = render_seg_masks(w, ego, {}, grid_100m());
  const Image img = m.road.to_image();
  // Grid row 112 (y just above -6.4) is image row 255 - 112 = 143.
  EXPECT_EQ(img.at(10, 255 - 112)[0], 255);
  EXPECT_EQ(img.at(10, 255 - 111)[0], 0);
}

TEST(SegMasks, ConfigurableGridAndBadConfig) {
  const StaticWorld w = tiny();
  Pose ego;
  ego.x_m = 50.0;
  SegConfig cfg;
  cfg.extent_m = 64.0;
  cfg.size_px = 128;  // 0.5 m cells: road y in [-6.4, 3.2) -> rows 51..70 (centres -6.25..3.25?)
  const SegMasks m = render_seg_masks(w, ego, {}, cfg);
  // centres y = -32 + (r + 0.5) * 0.5 in [-6.4, 3.2): r + 0.5 in [51.2, 70.4) -> r = 51..69.
  EXPECT_EQ(m.road.count(), 128 * 19);
  cfg.size_px = 0;
  EXPECT_THROW(render_seg_masks(w, ego, {}, cfg), Error);
}

TEST(SegMasks, ConfigFromYamlWithLimits) {
  SegConfig c = read_seg_config(
      YamlReader::load_string("{extent_m: 64, size_px: 128, lane_dashed: false}", "t.yaml"));
  EXPECT_DOUBLE_EQ(c.extent_m, 64.0);
  EXPECT_EQ(c.size_px, 128);
  EXPECT_DOUBLE_EQ(c.lane_width_m, 0.8);
  EXPECT_FALSE(c.lane_dashed);
  EXPECT_THROW(read_seg_config(YamlReader::load_string("{size_px: 0}", "t.yaml")), Error);
  EXPECT_THROW(read_seg_config(YamlReader::load_string("{size: 10}", "t.yaml")), Error);  // typo
  // Continuous lane lines paint more cells than dashes.
  const StaticWorld w = tiny();
  Pose ego;
  ego.x_m = 50.0;
  SegConfig solid = grid_100m();
  solid.lane_dashed = false;
  EXPECT_GT(render_seg_masks(w, ego, {}, solid).lane.count(),
            render_seg_masks(w, ego, {}, grid_100m()).lane.count());
  EXPECT_EQ(w.marking_polygons().size(), 4u + 12u);  // four solid lines + 12 dashes
}
