#include <gtest/gtest.h>

#include "coopsim/common/error.hpp"
#include "coopsim/raycast/lidar_config.hpp"

namespace coopsim::raycast {
namespace {

LidarConfig load(const std::string& yaml) {
  YamlReader root = YamlReader::load_string(yaml, "test.yaml");
  YamlReader lidar = root.child("lidar");
  return load_lidar_config(lidar);
}

// The error message must name the file and the dotted key.
void expect_rejected(const std::string& yaml, const std::string& key) {
  try {
    load(yaml);
    FAIL() << "accepted: " << yaml;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml: " + key), std::string::npos) << e.what();
  }
}

TEST(LidarConfig, DefaultsAreTheArchitectureSensor) {
  const LidarConfig c = load("lidar: {}");
  ASSERT_EQ(c.channels(), 64);
  EXPECT_DOUBLE_EQ(c.elevations_deg.front(), 2.0);
  EXPECT_DOUBLE_EQ(c.elevations_deg.back(), -24.8);
  EXPECT_NEAR(c.elevations_deg[1] - c.elevations_deg[0], -26.8 / 63.0, 1e-12);
  EXPECT_EQ(c.azimuth_steps, 2048);
  EXPECT_EQ(c.rays_per_sweep(), 131072u);
  EXPECT_DOUBLE_EQ(c.range_max_m, 120.0);
  EXPECT_DOUBLE_EQ(c.mount_z_m, 1.9);
  EXPECT_DOUBLE_EQ(c.range_noise_sigma_m, 0.02);
  EXPECT_DOUBLE_EQ(c.drop_probability, 0.1);
  EXPECT_DOUBLE_EQ(c.intensity_decay_per_m, 0.004);
}

TEST(LidarConfig, PresetThenOverrides) {
  const LidarConfig c = load("lidar: {preset: vlp32, range_max_m: 80, drop_probability: 0}");
  EXPECT_EQ(c.channels(), 32);
  EXPECT_EQ(c.azimuth_steps, 1800);
  EXPECT_DOUBLE_EQ(c.range_max_m, 80.0);
  EXPECT_DOUBLE_EQ(c.drop_probability, 0.0);
}

TEST(LidarConfig, UniformAndExplicitBeams) {
  const LidarConfig u =
      load("lidar: {channels: 5, elevation_top_deg: 4, elevation_bottom_deg: -4}");
  EXPECT_EQ(u.elevations_deg, (std::vector<double>{4, 2, 0, -2, -4}));
  const LidarConfig e = load("lidar: {elevation_list_deg: [3, 0.5, -7]}");
  EXPECT_EQ(e.elevations_deg, (std::vector<double>{3, 0.5, -7}));
}

TEST(LidarConfig, RejectsBadValuesNamingTheKey) {
  expect_rejected("lidar: {range_max_m: -5}", "lidar.range_max_m");
  expect_rejected("lidar: {range_max_m: 0}", "lidar.range_max_m");
  expect_rejected("lidar: {drop_probability: 1.5}", "lidar.drop_probability");
  expect_rejected("lidar: {range_noise_sigma_m: -0.1}", "lidar.range_noise_sigma_m");
  expect_rejected("lidar: {channels: 0}", "lidar.channels");
  expect_rejected("lidar: {azimuth_steps: 0}", "lidar.azimuth_steps");
  expect_rejected("lidar: {azimuth_steps: many}", "lidar.azimuth_steps");
  expect_rejected("lidar: {elevation_list_deg: [1, 2]}", "lidar.elevation_list_deg[1]");
  expect_rejected("lidar: {elevation_list_deg: [1, -95]}", "lidar.elevation_list_deg[1]");
  expect_rejected("lidar: {elevation_list_deg: [1], channels: 3}", "lidar.elevation_list_deg");
  expect_rejected("lidar: {elevation_top_deg: -30}", "lidar.elevation_top_deg");
  expect_rejected("lidar: {preset: hdl128}", "lidar.preset");
  expect_rejected("lidar: {rnage_max_m: 100}", "lidar.rnage_max_m");
}

TEST(LidarConfig, ValidateCatchesConfigsBuiltInCode) {
  LidarConfig c;
  c.elevations_deg.clear();
  EXPECT_THROW(c.validate(), Error);
  c = LidarConfig{};
  c.range_max_m = std::nan("");
  EXPECT_THROW(c.validate(), Error);
  c = LidarConfig{};
  EXPECT_NO_THROW(c.validate());
  EXPECT_THROW(lidar_preset("nope"), Error);
}

}  // namespace
}  // namespace coopsim::raycast
