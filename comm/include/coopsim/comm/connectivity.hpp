#pragma once
// The connectivity model: who hears whom, applied at the receiver. Pure C++ (no DDS),
// deterministic for a seed: every random draw comes from hash(seed, sender, receiver,
// step, purpose), never from call order, so one agent process computing only its own
// links gets the same answer as `coopsim run` computing all of them.
//
// Per step s and receiver r, each message m captured at step c = s - latency_steps by
// sender j goes through, in order:
//   outage          j offline at c (cav or area at its capture pose), or r at s
//   out_of_range    |pose_j(c) - pose_r(s)| > range_m (2-D distance)
//   over_max_partners  not among the max_partners nearest in-range senders of r
//   over_budget     the link's bytes this step would exceed budget_bytes_per_step
//                   (checked before loss: an over-budget message is never sent)
//   lost            Bernoulli p, or the link's Gilbert-Elliott state at step c (one
//                   draw per link and capture step: that step's messages share it)
//   expired         submitted after its delivery step had already been served
// and is delivered at s with the pose it was captured at. Gilbert-Elliott links start
// in the good state at step 0 and make one transition per step (before the loss draw of
// that step); a link's capture steps are expected not to decrease.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "coopsim/comm/connectivity_config.hpp"
#include "coopsim/comm/messages.hpp"

namespace coopsim::comm {

enum class LinkOutcome : uint8_t {
  delivered,
  outage,
  out_of_range,
  over_max_partners,
  lost,
  over_budget,
  expired
};
const char* to_string(LinkOutcome o);

// A message offered to the model by its sender (metadata only: the caller keeps the
// payload and finds it again by payload_id).
struct Offer {
  std::string sender;
  int64_t capture_step = 0;
  WirePose sender_pose;  // at capture
  uint64_t bytes = 0;    // on the wire (validation.hpp wire_bytes)
  uint64_t payload_id = 0;
};

struct Receiver {
  std::string id;
  WirePose pose;  // at the delivery step
};

struct LinkDecision {
  std::string sender, receiver;
  int64_t capture_step = 0, deliver_step = 0;
  uint64_t payload_id = 0;
  LinkOutcome outcome = LinkOutcome::delivered;
  double distance_m = 0.0;
  // budget_bytes_per_step / bytes when the message did not fit (what the sender's
  // sampling ratio must be scaled by), else 1.
  double fit_ratio = 1.0;
};

// The offer for a received (validated) feature message: its capture step and pose, and
// its wire size for the byte budget.
Offer make_offer(const FeatureMsg& msg, uint64_t payload_id);
// The CAVs of a world sample as receivers, at their poses of that step.
std::vector<Receiver> receivers_of(const WorldMsg& world);

class ConnectivityModel {
 public:
  ConnectivityModel(ConnectivityConfig config, uint64_t seed);

  // Queues a message captured at offer.capture_step; it is decided at
  // capture_step + latency_steps.
  void submit(const Offer& offer);

  // Decides every queued message due at `step` for each receiver (a receiver never
  // hears itself). Decisions come per receiver, ordered by distance then sender.
  // Steps must not decrease between calls.
  std::vector<LinkDecision> deliver(int64_t step, const std::vector<Receiver>& receivers);

  // The factor a sender must scale its sampling ratio by so that a message of `bytes`
  // fits the per-link budget (1 when it fits or the budget is unlimited). With
  // budget_policy lower_ratio the agent applies it before sending.
  double budget_ratio(uint64_t bytes) const;

  // True when `cav` at `pose` is offline at `step` (scheduled outages).
  bool offline(const std::string& cav, const WirePose& pose, int64_t step) const;

  const ConnectivityConfig& config() const { return config_; }

 private:
  bool link_lost(const std::string& sender, const std::string& receiver, int64_t step);
  double uniform(const std::string& sender, const std::string& receiver, int64_t step,
                 uint64_t purpose) const;

  ConnectivityConfig config_;
  uint64_t seed_;
  int64_t last_step_ = INT64_MIN;
  std::multimap<int64_t, Offer> queue_;  // by delivery step
  // Gilbert-Elliott state per (sender, receiver): last advanced step and bad flag.
  std::map<std::pair<std::string, std::string>, std::pair<int64_t, bool>> ge_state_;
};

}  // namespace coopsim::comm
