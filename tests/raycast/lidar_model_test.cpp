// The lidar model: beams and azimuths follow the config, determinism for a seed,
// independence from the thread count, several sensors in one pass.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "coopsim/common/cpu_isa.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/test_support/clouds.hpp"

#include "raycast_fixtures.hpp"

namespace coopsim::raycast {
namespace {
using namespace test;

// Every CPU-dispatched path (the caster's per-packet pass and Embree's kernels under
// the same cap) runs the beam tests, on any machine: the paths this CPU lacks are
// skipped with the reason printed. A path that shows up only on other CPUs (AVX2-only
// AMD EPYC kept the padding lanes of partial packets) is tested here too.
class LidarPath : public ::testing::TestWithParam<CpuIsa> {
 protected:
  void SetUp() override {
    if (!cpu_has_isa(GetParam())) {
      GTEST_SKIP() << "this CPU has no " << cpu_isa_name(GetParam()) << " (best "
                   << cpu_isa_name(cpu_isa_detected()) << ")";
    }
  }
  // The scene with Embree capped at the same level as the caster's pass.
  LidarScene scene(const StaticWorld& w) const {
    return LidarScene(w, embree_isa_config(GetParam()));
  }
  LidarCaster caster(const LidarConfig& c) const { return LidarCaster(c, GetParam()); }

  // In a closed room every ray returns: each ring must hold exactly azimuth_steps
  // points whose elevation is the ring's and whose azimuth is step c of the sweep.
  void expect_beams_follow(const LidarConfig& cfg_in) const {
    const LidarConfig cfg = exact_config(cfg_in);
    const LidarScene sc = scene(enclosed_world());
    const LidarCaster cs = caster(cfg);
    ASSERT_EQ(cs.path(), GetParam());
    const PointCloud c = cast_one(sc, cs, sensor_on(car_at(1.0, -2.0, 0.4)));
    if (c.size() != cfg.rays_per_sweep()) {
      for (std::size_t i = 0, k = 0; i < cfg.rays_per_sweep() && k < c.size(); ++i, ++k) {
        const int ring = int(i / cfg.azimuth_steps), col = int(i % cfg.azimuth_steps);
        double az = std::atan2(c.y[k], c.x[k]);
        if (az < -1e-6) az += 2.0 * kPi;
        if (c.ring[k] != ring || std::abs(az - 2.0 * kPi * col / cfg.azimuth_steps) > 1e-5) {
          ADD_FAILURE() << "unexpected point at ring " << ring << " col " << col;
          break;
        }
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
};

TEST_P(LidarPath, Hdl64BeamsAndAzimuths) {
  expect_beams_follow(lidar_preset("hdl64"));
}

TEST_P(LidarPath, Vlp32BeamsAndAzimuths) {
  const LidarConfig c = lidar_preset("vlp32");
  EXPECT_EQ(c.channels(), 32);
  EXPECT_DOUBLE_EQ(c.elevations_deg.front(), 15.0);
  EXPECT_DOUBLE_EQ(c.elevations_deg.back(), -25.0);
  expect_beams_follow(c);  // 1800 steps: the last packet of each ring is partial
}

TEST_P(LidarPath, ExplicitBeamListAndOddAzimuthCount) {
  LidarConfig c;
  c.elevations_deg = {10.0, 1.0, -3.0, -20.0};
  c.azimuth_steps = 100;
  expect_beams_follow(c);
}

// Half the rays miss (open sky, a flat world): the pass must drop misses, padding
// lanes and dropped rays alike, and the count must be what the bare loop counts.
TEST_P(LidarPath, MissesAndPaddingAreNeverPoints) {
  LidarConfig cfg = exact_config(lidar_preset("vlp32"));
  const LidarScene sc = scene(flat_world());
  const LidarCaster cs = caster(cfg);
  const SensorRequest s = sensor_on(car_at(0.0, 0.0));
  const PointCloud c = cast_one(sc, cs, s);
  EXPECT_GT(c.size(), 0u);
  EXPECT_LT(c.size(), cfg.rays_per_sweep());
  EXPECT_EQ(c.size(), cs.cast_bare(sc, {s}));
  for (std::size_t i = 0; i < c.size(); ++i) ASSERT_LT(c.z[i], 0.0f) << "point above the sensor";
}

INSTANTIATE_TEST_SUITE_P(Isa, LidarPath,
                         ::testing::Values(CpuIsa::kPortable, CpuIsa::kAvx2, CpuIsa::kAvx512),
                         [](const auto& info) { return std::string(cpu_isa_name(info.param)); });

TEST(LidarModel, SameSeedSameCloudOtherSeedOtherCloud) {
  LidarScene scene(enclosed_world());
  scene.set_vehicles({{car_at(10.0, 2.0), 1}});
  const LidarCaster caster{LidarConfig{}};
  const VehicleBox ego = car_at(0.0, 0.0);
  const PointCloud a = cast_one(scene, caster, sensor_on(ego, 1234));
  const PointCloud b = cast_one(scene, caster, sensor_on(ego, 1234));
  const PointCloud d = cast_one(scene, caster, sensor_on(ego, 1235));
  test_support::expect_same_cloud(a, b);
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

// The scene and sensors of the cross-path comparisons: vehicles, a building, two
// sensors (one inside the other's view), noise and drop-off on.
struct PathScene {
  StaticWorld world = [] {
    StaticWorld w = enclosed_world();
    w.buildings.push_back(box_building(12.0, 6.0, 18.0, 14.0, 9.0));
    return w;
  }();
  std::vector<VehicleInstance> vehicles = {
      {car_at(9.0, 1.0, 0.3), 11}, {car_at(-6.0, -4.0), 12}, {car_at(0.0, 0.0), 13}};
  std::vector<SensorRequest> sensors = {sensor_on(car_at(0.0, 0.0), 77),
                                        sensor_on(car_at(-6.0, -4.0), 78)};

  std::vector<PointCloud> cast(const LidarConfig& cfg, CpuIsa pass,
                               const std::string& embree_config) const {
    LidarScene scene(world, embree_config);
    scene.set_vehicles(vehicles);
    std::vector<PointCloud> clouds;
    LidarCaster(cfg, pass).cast(scene, sensors, clouds);
    return clouds;
  }
};

std::vector<CpuIsa> available_paths() {
  std::vector<CpuIsa> out;
  for (CpuIsa isa : {CpuIsa::kPortable, CpuIsa::kAvx2, CpuIsa::kAvx512}) {
    if (cpu_has_isa(isa)) {
      out.push_back(isa);
    } else {
      std::printf("[ SKIPPED  ] %s path: this CPU has no %s (best %s)\n", cpu_isa_name(isa),
                  cpu_isa_name(isa), cpu_isa_name(cpu_isa_detected()));
    }
  }
  return out;
}

// The caster's three passes give the same cloud, bit for bit (every field, intensity
// included: lidar_caster.cpp is compiled without FMA contraction), over the same
// Embree scene, for a preset with partial packets (vlp32) and one without (hdl64),
// and under each Embree level (the padding-lane bug showed only below AVX-512).
TEST(LidarModel, AllCasterPassesGiveIdenticalClouds) {
  const PathScene ps;
  const std::vector<CpuIsa> paths = available_paths();
  for (const char* preset : {"vlp32", "hdl64"}) {
    const LidarConfig cfg = lidar_preset(preset);
    for (CpuIsa embree : paths) {
      const std::vector<PointCloud> ref = ps.cast(cfg, paths.front(), embree_isa_config(embree));
      for (CpuIsa pass : paths) {
        if (pass == paths.front()) continue;
        const std::vector<PointCloud> got = ps.cast(cfg, pass, embree_isa_config(embree));
        for (std::size_t k = 0; k < ps.sensors.size(); ++k) {
          SCOPED_TRACE(std::string(preset) + " sensor " + std::to_string(k) + ", embree " +
                       cpu_isa_name(embree) + ": pass " + cpu_isa_name(pass) + " vs " +
                       cpu_isa_name(paths.front()));
          test_support::expect_same_cloud(ref[k], got[k]);
        }
      }
    }
  }
}

// Embree's own kernels differ by level (measured: SSE2 / AVX2 / AVX-512 traversal give
// ranges that differ in the last float bits, up to ~8e-6 m, and a ray grazing an edge
// or a corner may hit the neighbouring triangle or slip past to the wall behind).
// Same count and ring order; at most 0.1% of the points move by more than 1e-4 m or
// change label.
TEST(LidarModel, EmbreeLevelsAgreeWithinRounding) {
  const PathScene ps;
  const std::vector<CpuIsa> paths = available_paths();
  for (const char* preset : {"vlp32", "hdl64"}) {
    const LidarConfig cfg = lidar_preset(preset);
    const std::vector<PointCloud> ref =
        ps.cast(cfg, paths.front(), embree_isa_config(paths.front()));
    for (CpuIsa embree : paths) {
      const std::vector<PointCloud> got = ps.cast(cfg, paths.front(), embree_isa_config(embree));
      for (std::size_t k = 0; k < ps.sensors.size(); ++k) {
        SCOPED_TRACE(std::string(preset) + " sensor " + std::to_string(k) + ": embree " +
                     cpu_isa_name(embree) + " vs " + cpu_isa_name(paths.front()));
        const PointCloud &a = ref[k], &b = got[k];
        ASSERT_EQ(a.size(), b.size());
        std::size_t moved = 0, relabelled = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
          ASSERT_EQ(a.ring[i], b.ring[i]) << i;
          moved += std::abs(a.x[i] - b.x[i]) > 1e-4f || std::abs(a.y[i] - b.y[i]) > 1e-4f ||
                   std::abs(a.z[i] - b.z[i]) > 1e-4f;
          relabelled += a.label[i] != b.label[i];
        }
        EXPECT_LE(moved, a.size() / 1000) << moved << " of " << a.size();
        EXPECT_LE(relabelled, a.size() / 1000) << relabelled << " of " << a.size();
        std::printf(
            "%s sensor %zu, embree %s vs %s: %zu of %zu points moved > 0.1 mm, %zu "
            "relabelled\n",
            preset, k, cpu_isa_name(embree), cpu_isa_name(paths.front()), moved, a.size(),
            relabelled);
      }
    }
  }
}

// A path the CPU lacks is refused with the reason, never run.
TEST(LidarModel, PathTheCpuLacksIsRefused) {
  for (CpuIsa isa : {CpuIsa::kAvx2, CpuIsa::kAvx512}) {
    if (cpu_has_isa(isa)) continue;
    try {
      LidarCaster c(LidarConfig{}, isa);
      ADD_FAILURE() << "accepted " << cpu_isa_name(isa);
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(cpu_isa_name(isa)), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(LidarCaster(LidarConfig{}, CpuIsa::kPortable).path(), CpuIsa::kPortable);
  EXPECT_EQ(LidarCaster(LidarConfig{}).path(), cpu_isa_in_use());
}

}  // namespace
}  // namespace coopsim::raycast
