#pragma once
// Validation of received samples: nothing from the wire is trusted before it passes.
//
// Error model: a bad sample is never thrown as an error. validate() names the first
// reason it fails; an Inbox (inbox.hpp) drops it, counts it in DropCounters and logs
// once per sender. Checks, cheapest first: size limit, ids, step window, known sender,
// lengths and grid meta, index ranges, finite values.
#include <cstdint>
#include <optional>
#include <set>
#include <string>

#include "coopsim/comm/messages.hpp"
#include "coopsim/comm/topics.hpp"

namespace coopsim::comm {

enum class DropReason : uint8_t {
  oversized,           // payload over the topic's byte limit
  bad_id,              // empty or over-long agent / vehicle id
  future_step,         // step ahead of the receiver's current step
  stale_step,          // step older than the accepted window
  unknown_sender,      // not a CAV of the current world
  bad_lengths,         // sequence lengths inconsistent with each other (cell mask size,
                       // values != set bits x channels x bytes per value)
  bad_meta,            // grid meta / quantization kind / channel count out of limits
  index_out_of_range,  // a cell outside rows * cols (a cell-mask padding bit set)
  non_finite,          // NaN or inf in a value, scale or pose
};
inline constexpr size_t kDropReasonCount = 9;
const char* to_string(DropReason r);

// Per-reason counts of dropped samples, one named field per reason.
struct DropCounters {
  uint64_t oversized = 0, bad_id = 0, future_step = 0, stale_step = 0, unknown_sender = 0,
           bad_lengths = 0, bad_meta = 0, index_out_of_range = 0, non_finite = 0;
  void add(DropReason r);
  uint64_t get(DropReason r) const;
  uint64_t total() const;
};

struct ValidationLimits {
  int64_t max_age_steps = 5;     // accept steps in [current - max_age, current + max_future]
  int64_t max_future_steps = 0;  // 0: nothing from the future
  uint32_t max_grid_cells = 2048u * 2048u;
  uint32_t max_channels = 512;
  size_t max_bytes = 0;  // 0: the topic's max_sample_bytes from topics.hpp
};

// What the receiver knows when a sample arrives.
struct ValidationContext {
  int64_t current_step = 0;
  // The CAVs of the current world; nullptr skips the sender check (e.g. before the
  // first world sample, or topics whose sender is the bridge).
  const std::set<std::string>* known_senders = nullptr;
};

// The ids of the CAVs in a world sample: the known senders of that step.
std::set<std::string> cav_ids(const WorldMsg& world);

// Payload bytes of a message as serialized (XCDR1: 4-byte encapsulation header, each
// primitive aligned to its size, padded to a multiple of 4), i.e. the bytes on the wire
// minus RTPS headers; wire_size_test checks it against Cyclone's serializer.
size_t wire_bytes(const FeatureMsg& m);
size_t wire_bytes(const WorldMsg& m);
size_t wire_bytes(const PerceptionMsg& m);
size_t wire_bytes(const ControlMsg& m);
size_t wire_bytes(const ReadyMsg& m);
size_t wire_bytes(const PointsMsg& m);
size_t wire_bytes(const BoxesMsg& m);

// The first reason `m` must be dropped, or nullopt when it is usable.
std::optional<DropReason> validate(const FeatureMsg& m, const ValidationContext& ctx,
                                   const ValidationLimits& limits = {});
std::optional<DropReason> validate(const WorldMsg& m, const ValidationContext& ctx,
                                   const ValidationLimits& limits = {});
std::optional<DropReason> validate(const PerceptionMsg& m, const ValidationContext& ctx,
                                   const ValidationLimits& limits = {});
std::optional<DropReason> validate(const ControlMsg& m, const ValidationContext& ctx,
                                   const ValidationLimits& limits = {});
std::optional<DropReason> validate(const ReadyMsg& m, const ValidationContext& ctx,
                                   const ValidationLimits& limits = {});
std::optional<DropReason> validate(const PointsMsg& m, const ValidationContext& ctx,
                                   const ValidationLimits& limits = {});
std::optional<DropReason> validate(const BoxesMsg& m, const ValidationContext& ctx,
                                   const ValidationLimits& limits = {});

// The sender (agent) of a message, for logging and counting; "" for the world.
inline const std::string& sender_of(const FeatureMsg& m) {
  return m.sender;
}
inline const std::string& sender_of(const PerceptionMsg& m) {
  return m.agent;
}
inline const std::string& sender_of(const ControlMsg& m) {
  return m.agent;
}
inline const std::string& sender_of(const ReadyMsg& m) {
  return m.agent;
}
inline const std::string& sender_of(const PointsMsg& m) {
  return m.agent;
}
inline const std::string& sender_of(const BoxesMsg& m) {
  return m.agent;
}
const std::string& sender_of(const WorldMsg& m);

}  // namespace coopsim::comm
