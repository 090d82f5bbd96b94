#include "coopsim/raycast/lidar_config.hpp"

#include <cmath>
#include <sstream>

#include "coopsim/common/error.hpp"

namespace coopsim::raycast {
namespace {

[[noreturn]] void bad(const std::string& where, const std::string& key, const std::string& what) {
  throw Error(where + key, what);
}

void check_range(const std::string& where, const std::string& key, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream msg;
    msg << "value " << v << " outside [" << lo << ", " << hi << "]";
    bad(where, key, msg.str());
  }
}

}  // namespace

LidarConfig::LidarConfig() : elevations_deg(uniform_elevations_deg(64, 2.0, -24.8)) {}

std::vector<double> uniform_elevations_deg(int channels, double top_deg, double bottom_deg) {
  std::vector<double> out(static_cast<std::size_t>(std::max(channels, 0)));
  for (int i = 0; i < channels; ++i) {
    const double f = channels == 1 ? 0.0 : static_cast<double>(i) / (channels - 1);
    out[static_cast<std::size_t>(i)] = top_deg + f * (bottom_deg - top_deg);
  }
  return out;
}

LidarConfig lidar_preset(const std::string& name) {
  LidarConfig c;  // hdl64
  if (name == "hdl64") return c;
  if (name == "vlp32") {
    c.elevations_deg = uniform_elevations_deg(32, 15.0, -25.0);
    c.azimuth_steps = 1800;
    c.range_max_m = 200.0;
    return c;
  }
  throw Error("lidar preset", "unknown preset '" + name + "' (known: hdl64, vlp32)");
}

void LidarConfig::validate(const std::string& where) const {
  const int n = channels();
  if (n < 1 || n > LidarLimits::kMaxChannels) {
    bad(where, "channels",
        "need 1.." + std::to_string(LidarLimits::kMaxChannels) + " beams, got " +
            std::to_string(n));
  }
  for (int i = 0; i < n; ++i) {
    const double e = elevations_deg[static_cast<std::size_t>(i)];
    check_range(where, "elevation_list_deg[" + std::to_string(i) + "]", e, -90.0, 90.0);
    if (i > 0 && !(e < elevations_deg[static_cast<std::size_t>(i - 1)])) {
      bad(where, "elevation_list_deg[" + std::to_string(i) + "]",
          "elevations must be strictly decreasing (ring 0 = top beam)");
    }
  }
  if (azimuth_steps < LidarLimits::kMinAzimuthSteps ||
      azimuth_steps > LidarLimits::kMaxAzimuthSteps) {
    bad(where, "azimuth_steps",
        "value " + std::to_string(azimuth_steps) + " outside [1, " +
            std::to_string(LidarLimits::kMaxAzimuthSteps) + "]");
  }
  if (!(range_max_m > 0.0))
    bad(where, "range_max_m", "must be > 0, got " + std::to_string(range_max_m));
  check_range(where, "range_max_m", range_max_m, 0.0, LidarLimits::kMaxRangeM);
  check_range(where, "mount_x_m", mount_x_m, -LidarLimits::kMaxMountM, LidarLimits::kMaxMountM);
  check_range(where, "mount_y_m", mount_y_m, -LidarLimits::kMaxMountM, LidarLimits::kMaxMountM);
  check_range(where, "mount_z_m", mount_z_m, -LidarLimits::kMaxMountM, LidarLimits::kMaxMountM);
  check_range(where, "range_noise_sigma_m", range_noise_sigma_m, 0.0, LidarLimits::kMaxNoiseSigmaM);
  check_range(where, "drop_probability", drop_probability, 0.0, 1.0);
  check_range(where, "intensity_decay_per_m", intensity_decay_per_m, 0.0,
              LidarLimits::kMaxDecayPerM);
}

LidarConfig load_lidar_config(YamlReader& r) {
  std::string preset = "hdl64";
  r.get("preset", preset);
  LidarConfig c;
  try {
    c = lidar_preset(preset);
  } catch (const Error& e) {
    r.fail("preset", "unknown preset '" + preset + "' (known: hdl64, vlp32)");
  }

  const bool uniform =
      r.has("channels") || r.has("elevation_top_deg") || r.has("elevation_bottom_deg");
  if (uniform && r.has("elevation_list_deg")) {
    r.fail("elevation_list_deg", "give either elevation_list_deg or channels/elevation_*_deg");
  }
  if (uniform) {
    int channels = c.channels();
    double top = c.elevations_deg.front(), bottom = c.elevations_deg.back();
    r.get("channels", channels, 1, LidarLimits::kMaxChannels);
    r.get("elevation_top_deg", top, -90.0, 90.0);
    r.get("elevation_bottom_deg", bottom, -90.0, 90.0);
    if (channels > 1 && !(top > bottom)) {
      r.fail("elevation_top_deg", "must be above elevation_bottom_deg");
    }
    c.elevations_deg = uniform_elevations_deg(channels, top, bottom);
  }
  if (r.has("elevation_list_deg")) {
    r.get("elevation_list_deg", c.elevations_deg);
  }
  r.get("azimuth_steps", c.azimuth_steps, LidarLimits::kMinAzimuthSteps,
        LidarLimits::kMaxAzimuthSteps);
  r.get("range_max_m", c.range_max_m, 0.0, LidarLimits::kMaxRangeM);
  if (!(c.range_max_m > 0.0)) r.fail("range_max_m", "must be > 0");
  const double m = LidarLimits::kMaxMountM;
  r.get("mount_x_m", c.mount_x_m, -m, m);
  r.get("mount_y_m", c.mount_y_m, -m, m);
  r.get("mount_z_m", c.mount_z_m, -m, m);
  r.get("range_noise_sigma_m", c.range_noise_sigma_m, 0.0, LidarLimits::kMaxNoiseSigmaM);
  r.get("drop_probability", c.drop_probability, 0.0, 1.0);
  r.get("intensity_decay_per_m", c.intensity_decay_per_m, 0.0, LidarLimits::kMaxDecayPerM);
  r.finish();
  c.validate(r.file() + ": " + r.key_path(""));
  return c;
}

}  // namespace coopsim::raycast
