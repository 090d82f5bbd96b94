// Byte-exact wire form of SparseMessage (little-endian):
//   u32 magic 'CSM1' | u32 sender | u64 step | f64 x,y,z,yaw,pitch,roll
//   | u16 rows, cols, channels | u8 quant (0 fp16, 1 int8) | u8 0
//   | f32 x_min, y_min, cell, ratio | u32 points
//   | indices (u16 each, u32 when rows*cols > 65536)
//   | values (u16 fp16 or i8 each, points x channels) | int8 only: f32 scale per channel
#include <cstring>

#include "coopsim/common/error.hpp"
#include "coopsim/core_model/message.hpp"

namespace coopsim::core_model {

namespace {
constexpr std::uint32_t kMagic = 0x314d5343u;  // "CSM1"
constexpr size_t kHeaderBytes = 4 + 4 + 8 + 6 * 8 + 3 * 2 + 2 + 4 * 4 + 4;

class Writer {
 public:
  explicit Writer(size_t n) { buf_.reserve(n); }
  template <class T>
  void put(T v) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);  // host is little-endian (x86)
    buf_.insert(buf_.end(), p, p + sizeof(T));
  }
  std::vector<std::uint8_t> take() { return std::move(buf_); }

 private:
  std::vector<std::uint8_t> buf_;
};

class Reader {
 public:
  explicit Reader(const std::vector<std::uint8_t>& b) : b_(b) {}
  template <class T>
  T get() {
    if (pos_ + sizeof(T) > b_.size())
      throw Error("SparseMessage::deserialize",
                  "truncated message (" + std::to_string(b_.size()) + " bytes)");
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  size_t left() const { return b_.size() - pos_; }

 private:
  const std::vector<std::uint8_t>& b_;
  size_t pos_ = 0;
};
}  // namespace

size_t SparseMessage::wire_bytes() const {
  const size_t n = points();
  size_t bytes = kHeaderBytes + n * (wide_indices() ? 4 : 2);
  if (quant == WireQuant::kFp16) return bytes + n * channels * 2;
  return bytes + n * channels + channels * 4;
}

std::vector<std::uint8_t> SparseMessage::serialize() const {
  validate("SparseMessage::serialize");
  Writer w(wire_bytes());
  w.put(kMagic);
  w.put(sender_id);
  w.put(step);
  for (double v : {sender_pose.x_m, sender_pose.y_m, sender_pose.z_m, sender_pose.yaw_rad,
                   sender_pose.pitch_rad, sender_pose.roll_rad})
    w.put(v);
  w.put(rows);
  w.put(cols);
  w.put(channels);
  w.put(static_cast<std::uint8_t>(quant == WireQuant::kFp16 ? 0 : 1));
  w.put(static_cast<std::uint8_t>(0));
  w.put(x_min_m);
  w.put(y_min_m);
  w.put(cell_m);
  w.put(ratio);
  w.put(static_cast<std::uint32_t>(points()));
  const bool wide = wide_indices();
  for (std::uint32_t i : cell_indices) {
    if (wide)
      w.put(i);
    else
      w.put(static_cast<std::uint16_t>(i));
  }
  if (quant == WireQuant::kFp16) {
    for (std::uint16_t v : values_fp16) w.put(v);
  } else {
    for (std::int8_t v : values_int8) w.put(v);
    for (float s : channel_scale) w.put(s);
  }
  return w.take();
}

SparseMessage SparseMessage::deserialize(const std::vector<std::uint8_t>& bytes) {
  const std::string where = "SparseMessage::deserialize";
  Reader r(bytes);
  if (r.get<std::uint32_t>() != kMagic) throw Error(where, "bad magic (not a CSM1 message)");
  SparseMessage m;
  m.sender_id = r.get<std::uint32_t>();
  m.step = r.get<std::uint64_t>();
  m.sender_pose.x_m = r.get<double>();
  m.sender_pose.y_m = r.get<double>();
  m.sender_pose.z_m = r.get<double>();
  m.sender_pose.yaw_rad = r.get<double>();
  m.sender_pose.pitch_rad = r.get<double>();
  m.sender_pose.roll_rad = r.get<double>();
  m.rows = r.get<std::uint16_t>();
  m.cols = r.get<std::uint16_t>();
  m.channels = r.get<std::uint16_t>();
  const auto q = r.get<std::uint8_t>();
  if (q > 1) throw Error(where, "unknown quantization " + std::to_string(q));
  m.quant = q == 0 ? WireQuant::kFp16 : WireQuant::kInt8;
  r.get<std::uint8_t>();
  m.x_min_m = r.get<float>();
  m.y_min_m = r.get<float>();
  m.cell_m = r.get<float>();
  m.ratio = r.get<float>();
  const auto n = r.get<std::uint32_t>();
  if (n > static_cast<std::uint32_t>(m.rows) * m.cols)
    throw Error(where, "more points than grid cells");
  const bool wide = m.wide_indices();
  m.cell_indices.resize(n);
  for (auto& i : m.cell_indices) i = wide ? r.get<std::uint32_t>() : r.get<std::uint16_t>();
  const size_t nv = static_cast<size_t>(n) * m.channels;
  if (m.quant == WireQuant::kFp16) {
    m.values_fp16.resize(nv);
    for (auto& v : m.values_fp16) v = r.get<std::uint16_t>();
  } else {
    m.values_int8.resize(nv);
    for (auto& v : m.values_int8) v = r.get<std::int8_t>();
    m.channel_scale.resize(m.channels);
    for (auto& s : m.channel_scale) s = r.get<float>();
  }
  if (r.left() != 0) throw Error(where, std::to_string(r.left()) + " trailing bytes");
  m.validate(where);
  return m;
}

}  // namespace coopsim::core_model
