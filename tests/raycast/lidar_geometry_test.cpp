// Analytic geometry: ranges to a plane, hits on a box, occlusion, moving vehicles,
// the ego self-mask.
#include <gtest/gtest.h>

#include <cmath>

#include "raycast_fixtures.hpp"

namespace coopsim::raycast {
namespace {
using namespace test;

TEST(LidarGeometry, PlaneRangesAreExactWithoutNoise) {
  const LidarConfig cfg = exact_config();
  LidarScene scene(flat_world(0.0));
  const LidarCaster caster(cfg);
  const PointCloud c = cast_one(scene, caster, sensor_on(car_at(3.0, -7.0, 0.7)));
  // Beam r hits the ground at 1.9 / sin(-e_r) when that is within range.
  std::vector<std::size_t> expected_per_ring(cfg.elevations_deg.size(), 0), got(expected_per_ring);
  for (std::size_t r = 0; r < cfg.elevations_deg.size(); ++r) {
    const double e = deg_to_rad(cfg.elevations_deg[r]);
    if (e < 0.0 && 1.9 / std::sin(-e) <= cfg.range_max_m) expected_per_ring[r] = 2048;
  }
  ASSERT_GT(c.size(), 100000u);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double e = deg_to_rad(cfg.elevations_deg[c.ring[i]]);
    const double expect = 1.9 / std::sin(-e);
    ASSERT_NEAR(range_of(c, i), expect, 2e-5 * expect + 1e-4) << "ring " << c.ring[i];
    ASSERT_NEAR(c.z[i], -1.9, 1e-3);
    ASSERT_EQ(c.label[i], static_cast<std::uint8_t>(SemanticLabel::kTerrain));
    ASSERT_EQ(c.instance[i], kNoInstance);
    ASSERT_NEAR(c.intensity[i], std::exp(-0.004 * range_of(c, i)), 1e-6);
    ++got[c.ring[i]];
  }
  EXPECT_EQ(got, expected_per_ring);
}

TEST(LidarGeometry, PlaneRangesWithNoiseAndDropOff) {
  const LidarConfig cfg;  // sigma 0.02 m, p = 0.1
  LidarScene scene(flat_world(0.0));
  const LidarCaster caster(cfg);
  const PointCloud c = cast_one(scene, caster, sensor_on(car_at(0.0, 0.0), 99));
  std::size_t eligible = 0;
  for (double e_deg : cfg.elevations_deg) {
    const double e = deg_to_rad(e_deg);
    if (e < 0.0 && 1.9 / std::sin(-e) <= cfg.range_max_m) eligible += 2048;
  }
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double expect = 1.9 / std::sin(-deg_to_rad(cfg.elevations_deg[c.ring[i]]));
    const double res = range_of(c, i) - expect;
    ASSERT_LT(std::abs(res), 5.0 * 0.02) << "point " << i;
    sum += res, sum2 += res * res;
    ASSERT_NEAR(c.intensity[i], std::exp(-0.004 * range_of(c, i)), 1e-6);
  }
  const double n = static_cast<double>(c.size());
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 5.0 * 0.02 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.02, 0.02 * 0.02);
  // Drop-off: binomial(eligible, 0.1); 5 standard deviations.
  const double kept = n / static_cast<double>(eligible);
  EXPECT_NEAR(kept, 0.9, 5.0 * std::sqrt(0.09 / static_cast<double>(eligible)));
}

TEST(LidarGeometry, BoxIsHitOnItsSurfaceWithLabelAndInstance) {
  const LidarConfig cfg = exact_config();
  LidarScene scene(flat_world(-0.02));
  scene.set_vehicles({{car_at(15.0, 0.0), 42}});
  const LidarCaster caster(cfg);
  const PointCloud c = cast_one(scene, caster, sensor_on(car_at(0.0, 0.0)));
  std::size_t on_box = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double wx = c.x[i], wy = c.y[i], wz = c.z[i] + 1.9;  // ego at origin, yaw 0
    const bool inside = wx > 13.0 - 1e-3 && wx < 17.0 + 1e-3 && std::abs(wy) < 1.0 + 1e-3 &&
                        wz > -1e-3 && wz < 1.5 + 1e-3;
    if (c.label[i] == static_cast<std::uint8_t>(SemanticLabel::kVehicle)) {
      ++on_box;
      ASSERT_EQ(c.instance[i], 42);
      ASSERT_TRUE(inside) << wx << " " << wy << " " << wz;
      const double to_face = std::min(
          {std::abs(wx - 13.0), std::abs(wy - 1.0), std::abs(wy + 1.0), std::abs(wz - 1.5)});
      ASSERT_LT(to_face, 2e-3);  // visible faces: front, sides, roof
    } else {
      ASSERT_FALSE(inside) << "non-vehicle point inside the box";
    }
  }
  EXPECT_GT(on_box, 100u);
  // Straight ahead, beams with 1.9 + 13 tan(e) in [0, 1.5] hit the front face at x = 13.
  int checked = 0;
  for (int r = 0; r < cfg.channels(); ++r) {
    const double t = std::tan(deg_to_rad(cfg.elevations_deg[r]));
    if (1.9 + 13.0 * t < 0.01 || 1.9 + 13.0 * t > 1.49) continue;
    const long i = forward_point(c, r);
    ASSERT_GE(i, 0) << "ring " << r;
    EXPECT_NEAR(c.x[i], 13.0, 1e-4);
    EXPECT_NEAR(c.z[i], 13.0 * t, 1e-4);
    EXPECT_EQ(c.instance[i], 42);
    ++checked;
  }
  EXPECT_EQ(checked, 16);  // rings 9..24 (-1.83 to -8.21 deg)
}

TEST(LidarGeometry, RotatedBoxShowsItsSide) {
  LidarScene scene(flat_world(-0.02));
  scene.set_vehicles({{car_at(15.0, 0.0, kPi / 2), 5}});  // length now along y
  const LidarCaster caster(exact_config());
  const PointCloud c = cast_one(scene, caster, sensor_on(car_at(0.0, 0.0)));
  const long i = forward_point(c, 20);  // -6.5 deg: z = -1.6 at x = 14
  ASSERT_GE(i, 0);
  EXPECT_EQ(c.instance[i], 5);
  EXPECT_NEAR(c.x[i], 14.0, 1e-4);
}

TEST(LidarGeometry, VehicleBehindBuildingIsHiddenUntilTheBuildingGoes) {
  const LidarCaster caster(exact_config());
  auto vehicle_points = [&](const StaticWorld& w) {
    LidarScene scene(w);
    scene.set_vehicles({{car_at(15.0, 0.0), 3}});
    const PointCloud c = cast_one(scene, caster, sensor_on(car_at(0.0, 0.0)));
    std::size_t n = 0;
    for (std::size_t i = 0; i < c.size(); ++i) n += c.instance[i] == 3;
    return n;
  };
  StaticWorld with = flat_world(-0.02);
  with.buildings.push_back(box_building(8.0, -5.0, 10.0, 5.0, 10.0));
  EXPECT_EQ(vehicle_points(with), 0u);
  EXPECT_GT(vehicle_points(flat_world(-0.02)), 100u);
}

TEST(LidarGeometry, MovingAndRemovingVehiclesMovesTheirPoints) {
  const LidarConfig cfg = exact_config();
  LidarScene scene(flat_world(-0.02));
  const LidarCaster caster(cfg);
  const SensorRequest s = sensor_on(car_at(0.0, 0.0));
  const int ring = 12;  // -3.1 deg: the front face at x = 13 and at x = 18
  const double t = std::tan(deg_to_rad(cfg.elevations_deg[ring]));

  scene.set_vehicles({{car_at(15.0, 0.0), 1}, {car_at(0.0, 15.0, kPi / 2), 2}});
  PointCloud c = cast_one(scene, caster, s);
  long i = forward_point(c, ring);
  ASSERT_GE(i, 0);
  EXPECT_NEAR(c.x[i], 13.0, 1e-4);
  EXPECT_NEAR(c.z[i], 13.0 * t, 1e-4);
  std::size_t seen2 = 0;
  for (std::size_t k = 0; k < c.size(); ++k) seen2 += c.instance[k] == 2;
  EXPECT_GT(seen2, 100u);

  scene.set_vehicles({{car_at(20.0, 0.0), 1}});  // 1 moves 5 m, 2 leaves
  c = cast_one(scene, caster, s);
  i = forward_point(c, ring);
  ASSERT_GE(i, 0);
  EXPECT_EQ(c.instance[i], 1);
  EXPECT_NEAR(c.x[i], 18.0, 1e-4);
  EXPECT_NEAR(c.z[i], 18.0 * t, 1e-4);
  for (std::size_t k = 0; k < c.size(); ++k) ASSERT_NE(c.instance[k], 2);
  EXPECT_EQ(scene.vehicle_count(), 1u);

  // A disabled pool slot comes back with its new vehicle (id 9 in slot 1).
  scene.set_vehicles({{car_at(20.0, 0.0), 1}, {car_at(0.0, -15.0, kPi / 2), 9}});
  c = cast_one(scene, caster, s);
  std::size_t seen9 = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    seen9 += c.instance[k] == 9;
    ASSERT_NE(c.instance[k], 2);
    if (c.instance[k] == 9) {
      ASSERT_LT(c.y[k], -13.0f + 1e-3f);  // box spans y in [-17, -13]
    }
  }
  EXPECT_GT(seen9, 100u);
}

TEST(LidarGeometry, EgoBoxIsNeverHit) {
  LidarScene scene(flat_world(-0.02));
  VehicleBox ego = car_at(0.0, 0.0, 0.3);
  ego.height_m = 1.7;  // roof 0.2 m under the mount: the low beams graze it
  scene.set_vehicles({{ego, 7}, {car_at(12.0, 3.0), 8}});
  const LidarCaster caster(exact_config());
  auto count = [](const PointCloud& c, std::int32_t id) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < c.size(); ++i) n += c.instance[i] == id;
    return n;
  };
  const PointCloud masked = cast_one(scene, caster, sensor_on(ego));
  EXPECT_EQ(count(masked, 7), 0u);
  EXPECT_GT(count(masked, 8), 100u);
  // The same rays without the mask do hit the roof: the test above can fail.
  VehicleBox unmasked = ego;
  unmasked.length_m = unmasked.width_m = unmasked.height_m = 0.0;
  EXPECT_GT(count(cast_one(scene, caster, sensor_on(unmasked)), 7), 100u);
}

}  // namespace
}  // namespace coopsim::raycast

namespace coopsim::raycast {
namespace {
using namespace test;

TEST(LidarGeometry, MovedSceneKeepsWorking) {
  LidarScene a(flat_world(-0.02));
  a.set_vehicles({{car_at(15.0, 0.0), 4}});
  LidarScene b = std::move(a);
  b.set_vehicles({{car_at(20.0, 0.0), 4}});
  const PointCloud c = cast_one(b, LidarCaster{exact_config()}, sensor_on(car_at(0.0, 0.0)));
  const long i = forward_point(c, 12);
  ASSERT_GE(i, 0);
  EXPECT_EQ(c.instance[i], 4);
  EXPECT_NEAR(c.x[i], 18.0, 1e-4);
}

}  // namespace
}  // namespace coopsim::raycast

namespace coopsim::raycast {
namespace {
using namespace test;

TEST(LidarGeometry, WatertightSceneGivesTheSamePlaneRanges) {
  StaticWorld w = flat_world(0.0);
  w.watertight = true;
  LidarScene scene(w);
  const LidarConfig cfg = exact_config();
  const PointCloud c = cast_one(scene, LidarCaster{cfg}, sensor_on(car_at(0.0, 0.0)));
  ASSERT_GT(c.size(), 100000u);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double expect = 1.9 / std::sin(-deg_to_rad(cfg.elevations_deg[c.ring[i]]));
    ASSERT_NEAR(range_of(c, i), expect, 2e-5 * expect + 1e-4);
  }
}

}  // namespace
}  // namespace coopsim::raycast
