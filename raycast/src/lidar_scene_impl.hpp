#pragma once
// Private state of LidarScene, shared with the caster (hit -> label/instance tables).
#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

#include "coopsim/raycast/lidar_scene.hpp"
#include "embree_device.hpp"

namespace coopsim::raycast {

struct LidarScene::Impl {
  explicit Impl(const std::string& config) : device(config) {}
  ~Impl();

  EmbreeDevice device;
  RTCScene static_scene = nullptr;  // ground, markings, buildings (committed once)
  RTCScene box_scene = nullptr;     // unit box [-0.5, 0.5]^2 x [0, 1], shared by all vehicles
  RTCScene top_scene = nullptr;     // instances: static + one per vehicle
  unsigned static_inst_id = RTC_INVALID_GEOMETRY_ID;

  // Per-triangle labels of the static scene, indexed [geomID][primID].
  std::vector<std::vector<std::uint8_t>> static_labels;
  std::vector<const std::uint8_t*> label_ptr;  // static_labels[g].data(), for the hot loop
  // Vehicle instance pool; pool[i] holds this step's vehicle i when i < active.
  std::vector<RTCGeometry> pool;
  std::vector<unsigned> pool_geom_id;
  std::size_t active = 0;
  // Top-level geomID -> vehicle instance id (kNoInstance for the static instance).
  std::vector<std::int32_t> instance_of_geom;
  StaticSceneStats stats;
};

}  // namespace coopsim::raycast
