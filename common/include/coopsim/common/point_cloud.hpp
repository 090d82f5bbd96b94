#pragma once
// The lidar point cloud as every component sees it: raycast produces it, dataset
// stores it (PCD with label/instance/ring fields), core_model voxelizes it.
// Structure of arrays so BEV voxelization streams through memory.
#include <cstdint>
#include <vector>

namespace coopsim {

// Semantic classes of lidar points. Values are stored in files: never renumber.
enum class SemanticLabel : std::uint8_t {
  kNone = 0,  // no return / unknown
  kRoad = 1,
  kLaneMarking = 2,
  kTerrain = 3,
  kBuilding = 4,
  kVehicle = 5,
};

constexpr std::int32_t kNoInstance = -1;

struct PointCloud {
  // Coordinates in the sensor frame (x forward, y left, z up), metres.
  std::vector<float> x, y, z;
  std::vector<float> intensity;     // [0, 1]
  std::vector<std::uint8_t> label;  // SemanticLabel
  std::vector<std::int32_t> instance;  // vehicle instance id or kNoInstance
  std::vector<std::uint16_t> ring;     // beam index, 0 = top beam

  std::size_t size() const { return x.size(); }
  void clear() {
    x.clear(); y.clear(); z.clear(); intensity.clear(); label.clear(); instance.clear(); ring.clear();
  }
  void reserve(std::size_t n) {
    x.reserve(n); y.reserve(n); z.reserve(n); intensity.reserve(n); label.reserve(n);
    instance.reserve(n); ring.reserve(n);
  }
  void push_back(float px, float py, float pz, float i, SemanticLabel l, std::int32_t inst,
                 std::uint16_t r) {
    x.push_back(px); y.push_back(py); z.push_back(pz); intensity.push_back(i);
    label.push_back(static_cast<std::uint8_t>(l)); instance.push_back(inst); ring.push_back(r);
  }
};

}  // namespace coopsim
