#pragma once
// The lidar model: beams, azimuth steps, range, mount, noise. Defaults are the
// OPV2V/CARLA-like sensor of ARCHITECTURE.md (64 x 2048 rays per sweep, +2 to
// -24.8 deg, 120 m, 1.9 m mount, sigma 0.02 m, drop 0.1, intensity exp(-0.004 d)).
//
// YAML (all keys optional; `preset` is applied first, the other keys override it):
//   lidar:
//     preset: hdl64                # hdl64 | vlp32
//     channels: 64                 # uniform beams between the two elevations ...
//     elevation_top_deg: 2.0
//     elevation_bottom_deg: -24.8
//     elevation_list_deg: [2.0, 1.5, ...]  # ... or an explicit list, top beam first
//     azimuth_steps: 2048          # rays per beam per sweep (one sweep per step)
//     range_max_m: 120.0           # misses and farther hits give no point
//     mount_x_m: 0.0               # mount in the vehicle frame, from the box centre
//     mount_y_m: 0.0
//     mount_z_m: 1.9               # above the ground under the box centre
//     range_noise_sigma_m: 0.02    # Gaussian range noise
//     drop_probability: 0.1        # random drop-off per return
//     intensity_decay_per_m: 0.004 # intensity = exp(-decay * range)
//
// Out-of-range values are rejected with the file and key named, never clamped.
#include <string>
#include <vector>

#include "coopsim/common/yaml_config.hpp"

namespace coopsim::raycast {

struct LidarConfig {
  // Beam elevations in degrees, ring 0 = top beam, strictly decreasing.
  std::vector<double> elevations_deg;
  int azimuth_steps = 2048;
  double range_max_m = 120.0;
  double mount_x_m = 0.0, mount_y_m = 0.0, mount_z_m = 1.9;
  double range_noise_sigma_m = 0.02;
  double drop_probability = 0.1;
  double intensity_decay_per_m = 0.004;

  LidarConfig();  // the hdl64 preset
  int channels() const { return static_cast<int>(elevations_deg.size()); }
  std::size_t rays_per_sweep() const {
    return elevations_deg.size() * static_cast<std::size_t>(azimuth_steps);
  }
  // Throws coopsim::Error(key_prefix + "<key>", ...) on a bad value; used for configs
  // built in code, and by the YAML loader after reading.
  void validate(const std::string& key_prefix = "lidar config: ") const;
};

// Limits, in one place (also used by validate()).
struct LidarLimits {
  static constexpr int kMaxChannels = 512;
  static constexpr int kMinAzimuthSteps = 1, kMaxAzimuthSteps = 100000;
  static constexpr double kMaxRangeM = 2000.0;
  static constexpr double kMaxMountM = 20.0;
  static constexpr double kMaxNoiseSigmaM = 1.0;
  static constexpr double kMaxDecayPerM = 1.0;
};

// n beams uniform from top_deg down to bottom_deg (inclusive both ends).
std::vector<double> uniform_elevations_deg(int channels, double top_deg, double bottom_deg);

// Named presets: "hdl64" (64 beams +2..-24.8 deg, 2048 steps, 120 m) and "vlp32"
// (32 beams +15..-25 deg, 1800 steps, 200 m). Unknown name -> coopsim::Error.
LidarConfig lidar_preset(const std::string& name);

// Reads a `lidar` block (the reader points at it); rejects unknown keys.
LidarConfig load_lidar_config(YamlReader& reader);

}  // namespace coopsim::raycast
