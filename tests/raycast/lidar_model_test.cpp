// The lidar model: beams and azimuths follow the config, determinism for a seed,
// independence from the thread count, several sensors in one pass.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdlib>

#include "raycast_fixtures.hpp"

namespace coopsim::raycast {
namespace {
using namespace test;

// In a closed room every ray returns: each ring must hold exactly azimuth_steps
// points whose elevation is the ring's and whose azimuth is step c of the sweep.
void expect_beams_follow(const LidarConfig& cfg_in) {
  const LidarConfig cfg = exact_config(cfg_in);
  LidarScene scene(enclosed_world());
  const LidarCaster caster(cfg);
  const PointCloud c = cast_one(scene, caster, sensor_on(car_at(1.0, -2.0, 0.4)));
  if (c.size() != cfg.rays_per_sweep()) {
    for (std::size_t i = 0, k = 0; i < cfg.rays_per_sweep(); ++i) {
      const int ring = int(i / cfg.azimuth_steps), col = int(i % cfg.azimuth_steps);
      double az = std::atan2(c.y[k], c.x[k]);
      if (az < -1e-6) az += 2.0 * kPi;
      if (c.ring[k] != ring || std::abs(az - 2.0 * kPi * col / cfg.azimuth_steps) > 1e-5) {
        ADD_FAILURE() << "missing ring " << ring << " col " << col;
        break;
      }
      ++k;
    }
  }
  ASSERT_EQ(c.size(), cfg.rays_per_sweep());
  const int steps = cfg.azimuth_steps;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const int ring = static_cast<int>(i / static_cast<std::size_t>(steps));
    const int col = static_cast<int>(i % static_cast<std::size_t>(steps));
    ASSERT_EQ(c.ring[i], ring);
    const double elev = std::atan2(c.z[i], std::hypot(c.x[i], c.y[i]));
    ASSERT_NEAR(elev, deg_to_rad(cfg.elevations_deg[static_cast<std::size_t>(ring)]), 2e-6);
    double az = std::atan2(c.y[i], c.x[i]);
    if (az < -1e-6) az += 2.0 * kPi;
    ASSERT_NEAR(az, 2.0 * kPi * col / steps, 2e-6) << "ring " << ring << " col " << col;
  }
}

TEST(LidarModel, Hdl64BeamsAndAzimuths) {
  expect_beams_follow(lidar_preset("hdl64"));
}

TEST(LidarModel, Vlp32BeamsAndAzimuths) {
  const LidarConfig c = lidar_preset("vlp32");
  EXPECT_EQ(c.channels(), 32);
  EXPECT_DOUBLE_EQ(c.elevations_deg.front(), 15.0);
  EXPECT_DOUBLE_EQ(c.elevations_deg.back(), -25.0);
  expect_beams_follow(c);  // 1800 steps: the last packet of each ring is partial
}

TEST(LidarModel, ExplicitBeamListAndOddAzimuthCount) {
  LidarConfig c;
  c.elevations_deg = {10.0, 1.0, -3.0, -20.0};
  c.azimuth_steps = 100;
  expect_beams_follow(c);
}

TEST(LidarModel, SameSeedSameCloudOtherSeedOtherCloud) {
  LidarScene scene(enclosed_world());
  scene.set_vehicles({{car_at(10.0, 2.0), 1}});
  const LidarCaster caster{LidarConfig{}};
  const VehicleBox ego = car_at(0.0, 0.0);
  const PointCloud a = cast_one(scene, caster, sensor_on(ego, 1234));
  const PointCloud b = cast_one(scene, caster, sensor_on(ego, 1234));
  const PointCloud d = cast_one(scene, caster, sensor_on(ego, 1235));
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.intensity, b.intensity);
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.instance, b.instance);
  EXPECT_EQ(a.ring, b.ring);
  EXPECT_NE(a.size(), d.size());  // different rays dropped (binomial, n = 131072)
  EXPECT_NE(a.x, d.x);
}

TEST(LidarModel, ResultDoesNotDependOnThreadCount) {
  LidarScene scene(enclosed_world());
  const LidarCaster caster{LidarConfig{}};
  std::vector<SensorRequest> sensors;
  for (int k = 0; k < 4; ++k)
    sensors.push_back(sensor_on(car_at(3.0 * k, 0.0), sweep_seed(7, k, 3)));
  std::vector<PointCloud> one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    caster.cast(scene, sensors, one);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    caster.cast(scene, sensors, two);
  }
  ASSERT_EQ(one.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(one[k].x, two[k].x);
    EXPECT_EQ(one[k].ring, two[k].ring);
  }
}

TEST(LidarModel, SensorsInOnePassEqualSensorsAlone) {
  LidarScene scene(enclosed_world());
  scene.set_vehicles({{car_at(0.0, 0.0), 0}, {car_at(10.0, 5.0, 1.0), 1}, {car_at(-8.0, -3.0), 2}});
  const LidarCaster caster{LidarConfig{}};
  const std::vector<SensorRequest> sensors = {
      sensor_on(car_at(0.0, 0.0), sweep_seed(1, 0, 0)),
      sensor_on(car_at(10.0, 5.0, 1.0), sweep_seed(1, 1, 0)),
      sensor_on(car_at(-8.0, -3.0), sweep_seed(1, 2, 0))};
  std::vector<PointCloud> all;
  caster.cast(scene, sensors, all);
  ASSERT_EQ(all.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const PointCloud alone = cast_one(scene, caster, sensors[k]);
    EXPECT_EQ(all[k].x, alone.x);
    EXPECT_EQ(all[k].instance, alone.instance);
    for (std::size_t i = 0; i < alone.size(); ++i) {
      ASSERT_NE(alone.instance[i], static_cast<std::int32_t>(k)) << "sensor " << k << " saw itself";
    }
  }
  EXPECT_NE(sweep_seed(1, 0, 0), sweep_seed(1, 1, 0));
  EXPECT_NE(sweep_seed(1, 0, 0), sweep_seed(1, 0, 1));
  EXPECT_NE(sweep_seed(1, 0, 0), sweep_seed(2, 0, 0));
}

}  // namespace
}  // namespace coopsim::raycast

namespace coopsim::raycast {
namespace {
using namespace test;

// The AVX-512 compaction pass (used where the CPU has it) and the portable one give
// the same cloud; intensity may differ in the last bits (FMA contraction).
TEST(LidarModel, SimdAndScalarPassesAgree) {
  LidarScene scene(enclosed_world());
  scene.set_vehicles({{car_at(9.0, 1.0, 0.3), 11}, {car_at(-6.0, -4.0), 12}});
  const SensorRequest s = sensor_on(car_at(0.0, 0.0), 77);
  const LidarConfig cfg = lidar_preset("vlp32");  // partial last packets
  const LidarCaster fast{cfg};
  setenv("COOPSIM_RAYCAST_SIMD", "scalar", 1);
  const LidarCaster portable{cfg};
  unsetenv("COOPSIM_RAYCAST_SIMD");
  const PointCloud a = cast_one(scene, fast, s), b = cast_one(scene, portable, s);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.instance, b.instance);
  EXPECT_EQ(a.ring, b.ring);
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a.intensity[i], b.intensity[i], 1e-6f);
}

}  // namespace
}  // namespace coopsim::raycast
