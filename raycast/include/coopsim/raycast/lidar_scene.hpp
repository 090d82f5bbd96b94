#pragma once
// The Embree scene every lidar of a run casts into.
//
// Two levels: a static scene (ground, markings, buildings; per-triangle labels)
// built once, and a top-level scene (RTC_SCENE_FLAG_DYNAMIC, RTC_BUILD_QUALITY_LOW)
// holding one instance of it plus one instance per vehicle of a shared unit-box
// scene scaled by the instance transform. set_vehicles() only rewrites transforms and
// commits the top level (a few hundred instances: well under a millisecond).
//
// Error model: bad input geometry and every Embree error (reported through the
// device error callback) are thrown as coopsim::Error. Embree types stay private.
#include <memory>
#include <string>
#include <vector>

#include "coopsim/raycast/scene_input.hpp"

namespace coopsim::raycast {

class LidarScene {
 public:
  // Builds and commits the static part. `embree_config` is passed to rtcNewDevice
  // (e.g. "threads=1"); empty = Embree defaults.
  explicit LidarScene(const StaticWorld& world, const std::string& embree_config = "");
  ~LidarScene();
  LidarScene(const LidarScene&) = delete;
  LidarScene& operator=(const LidarScene&) = delete;
  LidarScene(LidarScene&&) noexcept;
  LidarScene& operator=(LidarScene&&) noexcept;

  const StaticSceneStats& stats() const;

  // Replaces this step's vehicles (boxes of their real size) and commits the top
  // level. Instance ids must be >= 0; sizes > 0; poses finite.
  void set_vehicles(const std::vector<VehicleInstance>& vehicles);
  std::size_t vehicle_count() const;

  struct Impl;  // private (lidar_scene_impl.hpp), used by the caster
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace coopsim::raycast
