// A cast cloud through the product's one PCD codec (dataset's), exactly, and the BEV
// picture convention.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "coopsim/common/error.hpp"
#include "coopsim/dataset/pcd_io.hpp"
#include "coopsim/raycast/cloud_io.hpp"
#include "coopsim/test_support/clouds.hpp"
#include "coopsim/test_support/temp_dir.hpp"
#include "raycast_fixtures.hpp"

namespace coopsim::raycast {
namespace {
using namespace test;

// One folder per process: the raycast suite also runs whole under each CPU cap, in
// parallel with its own tests under ctest -j.
std::string tmp_path(const std::string& name) {
  static const std::string dir = test_support::fresh_dir("raycast", "cloud_io");
  return dir + "/" + name;
}

TEST(CloudIo, PcdRoundTripIsExact) {
  LidarScene scene(enclosed_world());
  scene.set_vehicles({{car_at(8.0, 1.0), 77}});
  const LidarCaster caster{LidarConfig{}};
  const PointCloud a = cast_one(scene, caster, sensor_on(car_at(0.0, 0.0), 5));
  ASSERT_GT(a.size(), 100000u);
  const std::string path = tmp_path("roundtrip.pcd");
  dataset::write_pcd(path, a);
  const PointCloud b = dataset::read_pcd(path);
  test_support::expect_same_cloud(a, b);
  // Binary: 4 x 4 (xyz, intensity) + 4 (rgb, for Open3D) + 1 + 4 + 2 bytes per point
  // after a short header.
  EXPECT_LT(std::filesystem::file_size(path), a.size() * 27 + 1024);
}

TEST(CloudIo, PcdErrorsNameThePath) {
  try {
    dataset::read_pcd(tmp_path("missing.pcd"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.pcd"), std::string::npos) << e.what();
  }
  try {
    dataset::write_pcd("/nonexistent-dir/x.pcd", PointCloud{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.pcd"), std::string::npos) << e.what();
  }
}

TEST(CloudIo, BevPictureFollowsTheGridConvention) {
  PointCloud c;
  c.push_back(10.0f, 5.0f, -1.0f, 1.0f, SemanticLabel::kRoad, kNoInstance, 0);
  c.push_back(10.1f, 5.1f, 0.5f, 1.0f, SemanticLabel::kVehicle, 3, 0);  // same cell, higher
  c.push_back(-20.0f, -30.0f, -1.0f, 1.0f, SemanticLabel::kBuilding, kNoInstance, 0);
  c.push_back(80.0f, 0.0f, 0.0f, 1.0f, SemanticLabel::kRoad, kNoInstance, 0);  // off the grid
  const BevGrid grid;                                                          // 256 x 256, 0.4 m
  const Image img = render_bev(c, grid);
  ASSERT_EQ(img.width, 256);
  ASSERT_EQ(img.height, 256);
  // col = floor((x + 51.2) / 0.4), row = floor((y + 51.2) / 0.4), image y = 255 - row.
  const auto px = [&](int x, int y) {
    const std::uint8_t* p = img.at(x, y);
    return std::array<std::uint8_t, 3>{p[0], p[1], p[2]};
  };
  EXPECT_EQ(px(153, 255 - 140), label_colour(SemanticLabel::kVehicle));
  EXPECT_EQ(px(78, 255 - 53), label_colour(SemanticLabel::kBuilding));
  EXPECT_EQ(px(128, 255 - 128), (std::array<std::uint8_t, 3>{255, 255, 255}));  // ego
  EXPECT_EQ(px(10, 10), (std::array<std::uint8_t, 3>{0, 0, 0}));
  const std::string path = tmp_path("bev.png");
  save_bev_png(path, c, grid);
  const Image back = read_png(path);
  EXPECT_EQ(back.data, img.data);
}

}  // namespace
}  // namespace coopsim::raycast
