#pragma once
// Casting lidar sweeps into a LidarScene: all sensors of a step in one parallel pass
// (TBB over sensor x beam), coherent 16-ray packets of adjacent azimuths
// (rtcIntersect16 + RTC_INTERSECT_CONTEXT_FLAG_COHERENT).
//
// Ray model: beam r (ring r, 0 = top) at elevation e_r, azimuth step c at
// a_c = 2 pi c / azimuth_steps counter-clockwise from the vehicle's forward axis;
// one full sweep per call (no rolling shutter). A return at range d gets range noise
// N(0, sigma^2), is dropped with probability p, has intensity exp(-decay * d);
// misses (nothing within range_max_m) give no point. Points are in the sensor frame
// (x forward, y left, z up, origin at the mount), in ring-major, azimuth order.
//
// The ego vehicle is transparent to its own lidar: rays start where they leave the
// ego box, so the ego box is never hit (a zero-size box masks nothing, e.g. for a
// roadside sensor). Noise is a pure function of (seed, ray index): same seed, same
// cloud, whatever the thread count and whatever the CPU: the per-packet pass exists
// as portable, AVX2 and AVX-512 code (picked by common/cpu_isa.hpp, COOPSIM_MAX_ISA
// caps it) and all three give byte-identical clouds (tests/raycast compare them).
//
// Threading: cast() runs its own TBB pass; do not call LidarScene::set_vehicles()
// while a cast on that scene is running. Errors: coopsim::Error (Embree errors).
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "coopsim/common/cpu_isa.hpp"
#include "coopsim/common/geometry.hpp"
#include "coopsim/common/point_cloud.hpp"
#include "coopsim/raycast/lidar_config.hpp"
#include "coopsim/raycast/lidar_scene.hpp"

namespace coopsim::raycast {

struct SensorRequest {
  VehicleBox ego;          // the carrying vehicle: mount reference and self-mask
  std::uint64_t seed = 0;  // per-sensor, per-step; see sweep_seed()
};

// The one sensor pose of the product (the caster's ray frame, the agents' and the
// scorer's sensor frame, datasets' lidar_pose): the mount offset (mount_x/y/z_m of
// lidar_config.hpp) applied in the vehicle's yaw frame, pitch and roll 0 - a levelled
// lidar, the frame the BEV grid and every box transform assume. (SUMO's networks here
// are flat; on a sloped 3D network the sweep stays level.)
Pose sensor_pose(const VehicleBox& vehicle, const LidarConfig& lidar);

// Seed of one sensor's sweep at one step, derived from the run seed by hashing, so
// sensors and steps draw independent noise.
std::uint64_t sweep_seed(std::uint64_t run_seed, std::int64_t sensor_id, std::int64_t step);

class LidarCaster {
 public:
  // Validates the config. `path`: which per-packet pass to run; unset = the process's
  // level (cpu_isa_in_use()). A level this CPU lacks throws coopsim::Error.
  explicit LidarCaster(LidarConfig config, std::optional<CpuIsa> path = std::nullopt);
  ~LidarCaster();
  LidarCaster(LidarCaster&&) noexcept;
  LidarCaster& operator=(LidarCaster&&) noexcept;

  const LidarConfig& config() const;
  CpuIsa path() const;  // the per-packet pass this caster runs

  // One sweep per sensor; clouds is resized to sensors.size() and each cloud
  // overwritten (its capacity is reused from step to step).
  void cast(const LidarScene& scene, const std::vector<SensorRequest>& sensors,
            std::vector<PointCloud>& clouds) const;

  // Benchmark reference: the same rays through a bare rtcIntersect16 loop (no noise,
  // labels or output); returns the number of hits.
  std::uint64_t cast_bare(const LidarScene& scene, const std::vector<SensorRequest>& sensors) const;

  struct Tables;

 private:
  std::unique_ptr<Tables> tables_;
};

}  // namespace coopsim::raycast
