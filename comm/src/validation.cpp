#include "coopsim/comm/validation.hpp"

#include <cmath>

#include "coopsim/comm/cell_mask.hpp"

namespace coopsim::comm {

namespace {

using Result = std::optional<DropReason>;

bool finite_pose(const WirePose& p) {
  return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.z_m) &&
         std::isfinite(p.yaw_rad) && std::isfinite(p.pitch_rad);
}

bool bad_id(const std::string& id) {
  return id.empty() || id.size() > kMaxIdChars;
}

size_t byte_limit(Topic t, const ValidationLimits& l) {
  return l.max_bytes ? l.max_bytes : topic_spec(t).max_sample_bytes;
}

// The common header checks of every per-agent message: size, id, step window, sender.
template <class Msg>
Result check_header(const Msg& m, Topic t, const std::string& sender, int64_t step,
                    const ValidationContext& ctx, const ValidationLimits& l) {
  if (wire_bytes(m) > byte_limit(t, l)) return DropReason::oversized;
  if (bad_id(sender)) return DropReason::bad_id;
  if (step > ctx.current_step + l.max_future_steps) return DropReason::future_step;
  if (step < ctx.current_step - l.max_age_steps) return DropReason::stale_step;
  if (ctx.known_senders && !ctx.known_senders->count(sender)) return DropReason::unknown_sender;
  return std::nullopt;
}

bool finite_box(const WireBox& b) {
  return std::isfinite(b.x_m) && std::isfinite(b.y_m) && std::isfinite(b.z_m) &&
         std::isfinite(b.l_m) && std::isfinite(b.w_m) && std::isfinite(b.h_m) &&
         std::isfinite(b.yaw_rad) && std::isfinite(b.score);
}

// An IEEE half is inf or NaN when all five exponent bits are set (little-endian: the
// exponent sits in the second byte).
bool half_finite(uint8_t high_byte) {
  return (high_byte & 0x7C) != 0x7C;
}

}  // namespace

const char* to_string(DropReason r) {
  switch (r) {
    case DropReason::oversized:
      return "oversized";
    case DropReason::bad_id:
      return "bad_id";
    case DropReason::future_step:
      return "future_step";
    case DropReason::stale_step:
      return "stale_step";
    case DropReason::unknown_sender:
      return "unknown_sender";
    case DropReason::bad_lengths:
      return "bad_lengths";
    case DropReason::bad_meta:
      return "bad_meta";
    case DropReason::index_out_of_range:
      return "index_out_of_range";
    case DropReason::non_finite:
      return "non_finite";
  }
  return "unknown";
}

namespace {
uint64_t* counter(DropCounters& c, DropReason r) {
  switch (r) {
    case DropReason::oversized:
      return &c.oversized;
    case DropReason::bad_id:
      return &c.bad_id;
    case DropReason::future_step:
      return &c.future_step;
    case DropReason::stale_step:
      return &c.stale_step;
    case DropReason::unknown_sender:
      return &c.unknown_sender;
    case DropReason::bad_lengths:
      return &c.bad_lengths;
    case DropReason::bad_meta:
      return &c.bad_meta;
    case DropReason::index_out_of_range:
      return &c.index_out_of_range;
    case DropReason::non_finite:
      return &c.non_finite;
  }
  return &c.bad_meta;
}
}  // namespace

void DropCounters::add(DropReason r) {
  ++*counter(*this, r);
}
uint64_t DropCounters::get(DropReason r) const {
  return *counter(const_cast<DropCounters&>(*this), r);
}
uint64_t DropCounters::total() const {
  return oversized + bad_id + future_step + stale_step + unknown_sender + bad_lengths + bad_meta +
         index_out_of_range + non_finite;
}

Result validate(const FeatureMsg& m, const ValidationContext& ctx, const ValidationLimits& l) {
  if (auto r = check_header(m, Topic::features, m.sender, m.step, ctx, l)) return r;
  const bool known_kind =
      m.quantization == Quantization::fp16 || m.quantization == Quantization::int8;
  const uint64_t grid_cells = uint64_t(m.rows) * m.cols;
  if (!known_kind || m.rows == 0 || m.cols == 0 || grid_cells > l.max_grid_cells ||
      m.channels == 0 || m.channels > l.max_channels) {
    return DropReason::bad_meta;
  }
  if (m.scales.size() != m.channels) return DropReason::bad_lengths;
  // The cell mask: its size fixed by the grid, no bit past the grid, one value row per
  // set bit (cell_mask.hpp).
  if (const auto fault = check_cell_mask(m.cell_mask, grid_cells)) {
    return *fault == CellMaskFault::wrong_size ? DropReason::bad_lengths
                                               : DropReason::index_out_of_range;
  }
  const uint64_t expect_values =
      cell_mask_count(m.cell_mask) * m.channels * bytes_per_value(m.quantization);
  if (m.values.size() != expect_values) return DropReason::bad_lengths;
  if (!std::isfinite(m.cell_m) || !(m.cell_m > 0.0) || !(m.sampling_ratio >= 0.0f) ||
      !(m.sampling_ratio <= 1.0f)) {
    // NaN fails every comparison, so it lands here too; a NaN is reported as such.
    if (std::isnan(m.cell_m) || std::isnan(m.sampling_ratio)) return DropReason::non_finite;
    return DropReason::bad_meta;
  }
  if (!finite_pose(m.sender_pose) || !std::isfinite(m.origin_x_m) || !std::isfinite(m.origin_y_m)) {
    return DropReason::non_finite;
  }
  for (float s : m.scales) {
    if (!std::isfinite(s)) return DropReason::non_finite;
  }
  if (m.quantization == Quantization::fp16) {
    for (size_t i = 1; i < m.values.size(); i += 2) {
      if (!half_finite(m.values[i])) return DropReason::non_finite;
    }
  }
  return std::nullopt;
}

std::set<std::string> cav_ids(const WorldMsg& world) {
  std::set<std::string> ids;
  for (const auto& v : world.vehicles) {
    if (v.is_cav) ids.insert(v.id);
  }
  return ids;
}

const std::string& sender_of(const WorldMsg&) {
  static const std::string kBridge;
  return kBridge;
}

Result validate(const WorldMsg& m, const ValidationContext& ctx, const ValidationLimits& l) {
  if (wire_bytes(m) > byte_limit(Topic::world, l)) return DropReason::oversized;
  // The world drives the step: only an older-than-window world is suspicious.
  if (m.step < ctx.current_step - l.max_age_steps) return DropReason::stale_step;
  if (!std::isfinite(m.sim_time_s)) return DropReason::non_finite;
  if (m.scenario.size() > kMaxIdChars || m.method.size() > kMaxIdChars) return DropReason::bad_id;
  for (const auto& v : m.vehicles) {
    if (bad_id(v.id)) return DropReason::bad_id;
    if (!finite_pose(v.pose) || !std::isfinite(v.speed_mps) || !std::isfinite(v.length_m) ||
        !std::isfinite(v.width_m) || !std::isfinite(v.height_m)) {
      return DropReason::non_finite;
    }
  }
  return std::nullopt;
}

Result validate(const PerceptionMsg& m, const ValidationContext& ctx, const ValidationLimits& l) {
  if (auto r = check_header(m, Topic::perception, m.agent, m.step, ctx, l)) return r;
  for (const auto& b : m.boxes) {
    if (!finite_box(b)) return DropReason::non_finite;
  }
  for (const auto& s : m.segmentation) {
    if (uint64_t(s.rows) * s.cols > l.max_grid_cells) return DropReason::bad_meta;
    uint64_t sum = 0;
    for (uint32_t r : s.runs) sum += r;
    if (sum != uint64_t(s.rows) * s.cols) return DropReason::bad_lengths;
  }
  for (const auto& t : m.timings) {
    if (!std::isfinite(t.ms)) return DropReason::non_finite;
  }
  if (!finite_pose(m.sensor_pose)) return DropReason::non_finite;
  for (const auto& id : m.visible_ids) {
    if (bad_id(id)) return DropReason::bad_id;
  }
  return std::nullopt;
}

Result validate(const ControlMsg& m, const ValidationContext& ctx, const ValidationLimits& l) {
  if (auto r = check_header(m, Topic::control, m.agent, m.step, ctx, l)) return r;
  if (!std::isfinite(m.speed_mps)) return DropReason::non_finite;
  return std::nullopt;
}

Result validate(const ReadyMsg& m, const ValidationContext& ctx, const ValidationLimits& l) {
  return check_header(m, Topic::ready, m.agent, m.step, ctx, l);
}

Result validate(const PointsMsg& m, const ValidationContext& ctx, const ValidationLimits& l) {
  if (auto r = check_header(m, Topic::points, m.agent, m.step, ctx, l)) return r;
  if (m.x_m.size() != m.y_m.size() || m.x_m.size() != m.z_m.size()) {
    return DropReason::bad_lengths;
  }
  if (!finite_pose(m.pose)) return DropReason::non_finite;
  for (size_t i = 0; i < m.x_m.size(); ++i) {
    if (!std::isfinite(m.x_m[i]) || !std::isfinite(m.y_m[i]) || !std::isfinite(m.z_m[i])) {
      return DropReason::non_finite;
    }
  }
  return std::nullopt;
}

Result validate(const BoxesMsg& m, const ValidationContext& ctx, const ValidationLimits& l) {
  if (auto r = check_header(m, Topic::boxes, m.agent, m.step, ctx, l)) return r;
  if (!finite_pose(m.pose)) return DropReason::non_finite;
  for (const auto& b : m.boxes) {
    if (!finite_box(b)) return DropReason::non_finite;
  }
  return std::nullopt;
}

}  // namespace coopsim::comm
