#include "coopsim/agent/agent_wire.hpp"

#include <algorithm>
#include <cstring>

#include "coopsim/comm/cell_mask.hpp"
#include "coopsim/comm/quantization.hpp"
#include "coopsim/common/error.hpp"

namespace coopsim::agent {

comm::WirePose to_wire(const Pose& p) {
  return comm::WirePose{p.x_m, p.y_m, p.z_m, p.yaw_rad, p.pitch_rad};
}

Pose from_wire(const comm::WirePose& p) {
  Pose out;
  out.x_m = p.x_m;
  out.y_m = p.y_m;
  out.z_m = p.z_m;
  out.yaw_rad = p.yaw_rad;
  out.pitch_rad = p.pitch_rad;
  return out;
}

comm::FeatureMsg to_feature_msg(const core_model::SparseMessage& m, const std::string& sender) {
  comm::FeatureMsg f;
  f.sender = sender;
  f.step = static_cast<std::int64_t>(m.step);
  f.sender_pose = to_wire(m.sender_pose);
  f.rows = m.rows;
  f.cols = m.cols;
  f.cell_m = m.cell_m;
  f.origin_x_m = m.x_min_m;
  f.origin_y_m = m.y_min_m;
  f.channels = m.channels;
  f.sampling_ratio = m.ratio;
  // Bitmask on the wire (comm/cell_mask.hpp), uint32 indices in memory.
  f.cell_mask = comm::encode_cell_mask(m.cell_indices, std::uint64_t(m.rows) * m.cols);
  if (m.quant == core_model::WireQuant::kFp16) {
    f.quantization = comm::Quantization::fp16;
    f.scales.assign(m.channels, 1.0f);
    f.values.resize(m.values_fp16.size() * 2);
    for (size_t i = 0; i < m.values_fp16.size(); ++i) {  // little-endian on the wire
      f.values[2 * i] = static_cast<std::uint8_t>(m.values_fp16[i] & 0xFF);
      f.values[2 * i + 1] = static_cast<std::uint8_t>(m.values_fp16[i] >> 8);
    }
  } else {
    f.quantization = comm::Quantization::int8;
    f.scales = m.channel_scale;
    f.values.resize(m.values_int8.size());
    std::memcpy(f.values.data(), m.values_int8.data(), f.values.size());
  }
  return f;
}

core_model::SparseMessage from_feature_msg(const comm::FeatureMsg& f, std::uint32_t sender_id) {
  const std::string where = "feature message of " + f.sender;
  if (f.rows > 65535 || f.cols > 65535 || f.channels > 65535)
    throw Error(where, "grid larger than the model's message format");
  core_model::SparseMessage m;
  m.sender_id = sender_id;
  m.step = static_cast<std::uint64_t>(f.step);
  m.sender_pose = from_wire(f.sender_pose);
  m.rows = static_cast<std::uint16_t>(f.rows);
  m.cols = static_cast<std::uint16_t>(f.cols);
  m.channels = static_cast<std::uint16_t>(f.channels);
  m.x_min_m = static_cast<float>(f.origin_x_m);
  m.y_min_m = static_cast<float>(f.origin_y_m);
  m.cell_m = static_cast<float>(f.cell_m);
  m.ratio = f.sampling_ratio;
  m.cell_indices = comm::decode_cell_mask(f.cell_mask, std::uint64_t(f.rows) * f.cols);
  m.quant = f.quantization == comm::Quantization::fp16 ? core_model::WireQuant::kFp16
                                                       : core_model::WireQuant::kInt8;
  // The receiving inbox validated the message (comm/validation.hpp: lengths, index
  // range, finite values): it is not checked again here, and the values are taken as
  // they came, without a dequantize -> requantize round (fp16 bits, or int8 with the
  // sender's scales). Only an fp16 message with non-unit scales (not what coopsim
  // sends) is rescaled, which needs the round.
  const bool unit_scales =
      std::all_of(f.scales.begin(), f.scales.end(), [](float s) { return s == 1.0f; });
  if (m.quant == core_model::WireQuant::kInt8) {
    m.values_int8.resize(f.values.size());
    std::memcpy(m.values_int8.data(), f.values.data(), f.values.size());
    m.channel_scale = f.scales;
  } else if (unit_scales) {
    m.values_fp16.resize(f.values.size() / 2);
    for (size_t i = 0; i < m.values_fp16.size(); ++i)  // little-endian on the wire
      m.values_fp16[i] = static_cast<std::uint16_t>(f.values[2 * i] | (f.values[2 * i + 1] << 8));
  } else {
    m.set_values(comm::dequantize_features(f));
  }
  return m;
}

void thin_message(core_model::SparseMessage& m, size_t keep) {
  const size_t n = m.points();
  if (keep >= n) return;
  const size_t ch = m.channels;
  std::vector<std::uint32_t> idx;
  std::vector<float> vals;
  const std::vector<float> all = m.values();
  // Evenly spaced picks keep the indices strictly increasing and spread over the map.
  for (size_t k = 0; k < keep; ++k) {
    const size_t i = k * n / keep;
    idx.push_back(m.cell_indices[i]);
    vals.insert(vals.end(), all.begin() + i * ch, all.begin() + (i + 1) * ch);
  }
  m.ratio = m.ratio * static_cast<float>(keep) / static_cast<float>(n);
  m.cell_indices = std::move(idx);
  m.set_values(vals);
}

comm::WireBox to_wire(const BevBox& b) {
  return comm::WireBox{static_cast<float>(b.x_m),     static_cast<float>(b.y_m),
                       static_cast<float>(b.z_m),     static_cast<float>(b.length_m),
                       static_cast<float>(b.width_m), static_cast<float>(b.height_m),
                       static_cast<float>(b.yaw_rad), static_cast<float>(b.score)};
}

BevBox from_wire(const comm::WireBox& w) {
  BevBox b;
  b.x_m = w.x_m;
  b.y_m = w.y_m;
  b.z_m = w.z_m;
  b.length_m = w.l_m;
  b.width_m = w.w_m;
  b.height_m = w.h_m;
  b.yaw_rad = w.yaw_rad;
  b.score = w.score;
  return b;
}

std::vector<comm::WireBox> to_wire(const std::vector<BevBox>& boxes) {
  std::vector<comm::WireBox> out;
  out.reserve(boxes.size());
  for (const BevBox& b : boxes) out.push_back(to_wire(b));
  return out;
}

std::vector<BevBox> from_wire(const std::vector<comm::WireBox>& boxes) {
  std::vector<BevBox> out;
  out.reserve(boxes.size());
  for (const comm::WireBox& b : boxes) out.push_back(from_wire(b));
  return out;
}

comm::SegmentationRle encode_rle(const std::vector<std::uint8_t>& mask, std::uint32_t rows,
                                 std::uint32_t cols, std::uint8_t class_id) {
  comm::SegmentationRle r;
  r.class_id = class_id;
  r.rows = rows;
  r.cols = cols;
  bool current = false;  // runs alternate, starting with zeros
  std::uint32_t run = 0;
  for (std::uint8_t v : mask) {
    const bool on = v != 0;
    if (on != current) {
      r.runs.push_back(run);
      run = 0;
      current = on;
    }
    ++run;
  }
  r.runs.push_back(run);
  return r;
}

std::vector<std::uint8_t> decode_rle(const comm::SegmentationRle& r) {
  const std::uint64_t n = static_cast<std::uint64_t>(r.rows) * r.cols;
  std::vector<std::uint8_t> out;
  out.reserve(n);
  std::uint8_t v = 0;
  for (std::uint32_t run : r.runs) {
    if (out.size() + run > n) throw Error("segmentation RLE", "runs exceed rows * cols");
    out.insert(out.end(), run, v);
    v = v ? 0 : 1;
  }
  if (out.size() != n) throw Error("segmentation RLE", "runs do not cover rows * cols");
  return out;
}

comm::PointsMsg to_points_msg(const PointCloud& cloud, const Pose& pose, const std::string& agent,
                              std::int64_t step) {
  comm::PointsMsg m;
  m.agent = agent;
  m.step = step;
  m.pose = to_wire(pose);
  m.x_m = cloud.x;
  m.y_m = cloud.y;
  m.z_m = cloud.z;
  return m;
}

PointCloud from_points_msg(const comm::PointsMsg& m) {
  PointCloud c;
  c.reserve(m.x_m.size());
  for (size_t i = 0; i < m.x_m.size(); ++i)
    c.push_back(m.x_m[i], m.y_m[i], m.z_m[i], 0.0f, SemanticLabel::kNone, kNoInstance, 0);
  return c;
}

comm::BoxesMsg to_boxes_msg(const std::vector<BevBox>& boxes, const Pose& pose,
                            const std::string& agent, std::int64_t step) {
  comm::BoxesMsg m;
  m.agent = agent;
  m.step = step;
  m.pose = to_wire(pose);
  m.boxes = to_wire(boxes);
  return m;
}

}  // namespace coopsim::agent
