#pragma once
// The sparse feature message one agent broadcasts (CORE's f_COM output), as plain
// data so that comm/ can map the same fields onto its IDL type.
//
// Only cells where the sender's lidar put points are ever sent (ops.hpp valid_cells);
// the receiver treats every cell not listed as "no data" (validity mask, exactly 0
// after decompression). Values are [point][channel] (channels innermost), quantized
// for the wire (compression.quant):
//   int8 (default): q = round(v / s_c), s_c = max_points |v_c| / 127 per channel;
//                   |error| <= s_c / 2. 1 B a value: 16 B a cell at C' = 16.
//   fp16:           IEEE half, round-to-nearest-even. |error| <= 2^-11 |v| for
//                   |v| >= 2^-14, <= 2^-25 below; |v| > 65504 is refused (Error).
// cell_indices are the in-memory form; on the wire they are a bitmask of rows x cols
// bits (comm/cell_mask.hpp).
// It has no serialization of its own: on the wire it is comm's FeatureMsg (agent's
// wire adapter maps the fields, comm validates what arrives and counts its bytes), the
// one wire form and byte count of runs, eval and the server.
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/common/geometry.hpp"
#include "coopsim/common/half_float.hpp"
#include "coopsim/core_model/config.hpp"

namespace coopsim::core_model {

struct SparseMessage {
  std::uint32_t sender_id = 0;
  std::uint64_t step = 0;
  Pose sender_pose;  // sensor pose in the world frame
  // Message grid: rows x cols cells of cell_m over the sender's BEV extent.
  std::uint16_t rows = 0, cols = 0, channels = 0;
  float x_min_m = 0, y_min_m = 0, cell_m = 0;
  // Fraction of the whole grid sent: K x R of the valid cells, so K x R x (valid / all);
  // 0 for an agent that saw nothing.
  float ratio = 1.0f;
  WireQuant quant = WireQuant::kInt8;
  std::vector<std::uint32_t> cell_indices;  // row * cols + col, strictly increasing
  std::vector<std::uint16_t> values_fp16;   // fp16 bits, size = points x channels
  std::vector<std::int8_t> values_int8;     // int8, size = points x channels
  std::vector<float> channel_scale;         // int8 only: s_c per channel

  size_t points() const { return cell_indices.size(); }

  // Fills the values from floats ([point][channel]) with this->quant.
  void set_values(const std::vector<float>& values);
  std::vector<float> values() const;  // dequantized, [point][channel]
  // Throws Error when sizes or indices are inconsistent.
  void validate(const std::string& where) const;
};

// fp16 codec shared with comm/: common/half_float.hpp.
using coopsim::float_to_half;
using coopsim::half_to_float;

}  // namespace coopsim::core_model
