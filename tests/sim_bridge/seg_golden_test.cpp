// Golden masks: urban_grid at a fixed pose with four vehicles, against PNGs committed
// in tests/data/golden (made with `coopsim world render`, checked by eye). A change in
// the net, the surfaces or the rasteriser that moves more than 0.5 % of the cells
// fails here.
#include <gtest/gtest.h>

#include "coopsim/common/error.hpp"
#include "coopsim/common/image.hpp"
#include "coopsim/sim_bridge/seg_masks.hpp"
#include "coopsim/sim_bridge/seg_vehicles_file.hpp"

using namespace coopsim;
using namespace coopsim::sim_bridge;

namespace {

const std::string kRoot = std::string(COOPSIM_SOURCE_DIR);

double agreement(const Image& a, const Image& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  if (a.width != b.width || a.height != b.height || a.channels != 1 || b.channels != 1) return 0.0;
  size_t same = 0;
  for (size_t i = 0; i < a.data.size(); ++i) same += (a.data[i] > 127) == (b.data[i] > 127);
  return static_cast<double>(same) / a.data.size();
}

}  // namespace

TEST(SegGolden, UrbanGridMasksMatchTheGoldens) {
  const StaticWorld w = load_static_world(kRoot + "/scenarios/urban_grid/urban_grid.net.xml",
                                          {kRoot + "/scenarios/urban_grid/urban_grid.poly.xml"});
  const auto vehicles = read_vehicle_boxes(kRoot + "/tests/data/golden/urban_grid_vehicles.txt");
  ASSERT_EQ(vehicles.size(), 4u);
  Pose ego;
  ego.x_m = 205.0;
  ego.y_m = 195.2;
  ego.yaw_rad = deg_to_rad(20.0);
  SegConfig at_100m;  // the goldens were rendered on a 100 m grid (the default was then)
  at_100m.extent_m = 100.0;
  at_100m.lane_width_m = 0.2;  // ... with 0.2 m lane markings (the default is now 0.8 m)
  const SegMasks m = render_seg_masks(w, ego, vehicles, at_100m);
  const std::pair<const char*, const BevMask*> masks[] = {
      {"road", &m.road}, {"lane", &m.lane}, {"vehicle", &m.vehicle}};
  for (const auto& [name, mask] : masks) {
    const Image golden = read_png(kRoot + "/tests/data/golden/urban_grid_" + name + ".png");
    const double a = agreement(mask->to_image(), golden);
    EXPECT_GE(a, 0.995) << name;
    std::printf("[ info ] %s mask agreement %.5f (%d cells set)\n", name, a, mask->count());
  }
  // Sanity of the goldens themselves: the pose is on a 4-lane street near a junction.
  EXPECT_GT(m.road.count(), 10000);
  EXPECT_GT(m.lane.count(), 1000);
  EXPECT_GT(m.vehicle.count(), 400);
}

TEST(SegGolden, VehiclesFileErrorsNameTheLine) {
  EXPECT_THROW(read_vehicle_boxes(kRoot + "/tests/data/nope.txt"), Error);
  try {
    read_vehicle_boxes(kRoot + "/tests/data/tiny.poly.xml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("tiny.poly.xml:1"), std::string::npos) << e.what();
  }
}
