#pragma once
// Plain C++ messages carried on the coopsim DDS topics (see topics.hpp for names and
// QoS). These are what the rest of the product sees: no DDS or generated types here.
// Frames and units follow common/geometry.hpp.
#include <cstdint>
#include <string>
#include <vector>

namespace coopsim::comm {

// The pose part that travels on the wire (roll is not simulated).
struct WirePose {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double yaw_rad = 0.0, pitch_rad = 0.0;
};

struct VehicleState {
  std::string id, type;
  WirePose pose;
  double speed_mps = 0.0;
  double length_m = 0.0, width_m = 0.0, height_m = 0.0;
  bool is_cav = false;
};

// coopsim_world. scenario / method / seed describe the run, so a server that only
// listens to the domain can name what it records (empty / 0 when the bridge does not know).
struct WorldMsg {
  int64_t step = 0;
  double sim_time_s = 0.0;
  std::vector<VehicleState> vehicles;
  std::string scenario, method;
  uint64_t seed = 0;
};

enum class Quantization : uint8_t { fp16 = 0, int8 = 1 };
// Bytes one quantized value occupies on the wire.
inline size_t bytes_per_value(Quantization q) {
  return q == Quantization::fp16 ? 2 : 1;
}

// coopsim_features: sparse compressed features. `cell_mask` has one bit per grid cell
// (cell_mask.hpp); `values` is cell-major: for the k-th set bit and channel c, the
// value starts at byte (k * channels + c) * bytes_per_value(quantization); fp16 is
// little-endian IEEE half. Dequantized value = decoded * scales[c] (int8: q * scale;
// fp16: half * scale).
struct FeatureMsg {
  std::string sender;
  int64_t step = 0;
  WirePose sender_pose;  // at capture
  uint32_t rows = 0, cols = 0;
  double cell_m = 0.0, origin_x_m = 0.0, origin_y_m = 0.0;
  uint32_t channels = 0;
  float sampling_ratio = 0.0f;
  Quantization quantization = Quantization::fp16;
  std::vector<float> scales;
  std::vector<uint8_t> cell_mask;  // ceil(rows * cols / 8) bytes
  std::vector<uint8_t> values;
};

struct WireBox {
  float x_m = 0, y_m = 0, z_m = 0, l_m = 0, w_m = 0, h_m = 0, yaw_rad = 0, score = 0;
};

// Binary mask of one class, run-length encoded row-major; runs alternate starting with
// a run of zeros (possibly of length 0) and sum to rows * cols.
struct SegmentationRle {
  uint8_t class_id = 0;
  uint32_t rows = 0, cols = 0;
  std::vector<uint32_t> runs;
};

struct StageTiming {
  std::string stage;
  double ms = 0.0;
};

// coopsim_perception
struct PerceptionMsg {
  std::string agent;
  int64_t step = 0;
  std::vector<WireBox> boxes;
  std::vector<SegmentationRle> segmentation;
  std::vector<std::string> partners_used;
  uint64_t bytes_in = 0, bytes_out = 0;
  std::vector<StageTiming> timings;
  // The scorer's inputs that only the agent knows: the lidar pose the boxes are relative
  // to, and the vehicles its own lidar hit this step (a GT vehicle counts as visible when
  // any CAV's lidar hit it: the union over the step's perception messages).
  WirePose sensor_pose;
  std::vector<std::string> visible_ids;
};

// coopsim_control
struct ControlMsg {
  std::string agent;
  int64_t step = 0;
  double speed_mps = 0.0;
};

// coopsim_ready
struct ReadyMsg {
  std::string agent;
  int64_t step = 0;
};

// coopsim_points: raw points (sensor frame) for the `early` baseline.
struct PointsMsg {
  std::string agent;
  int64_t step = 0;
  WirePose pose;
  std::vector<float> x_m, y_m, z_m;
};

// coopsim_boxes: detections for the `late` baseline.
struct BoxesMsg {
  std::string agent;
  int64_t step = 0;
  WirePose pose;
  std::vector<WireBox> boxes;
};

}  // namespace coopsim::comm
