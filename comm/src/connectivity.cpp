#include "coopsim/comm/connectivity.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "coopsim/comm/validation.hpp"
#include "link_random.hpp"

namespace coopsim::comm {

namespace {

enum Purpose : uint64_t { kBernoulli = 1, kGeTransition = 2, kGeLoss = 3 };

double distance_2d_m(const WirePose& a, const WirePose& b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

struct Candidate {
  const Offer* offer;
  double distance_m;
};

}  // namespace

const char* to_string(LinkOutcome o) {
  switch (o) {
    case LinkOutcome::delivered:
      return "delivered";
    case LinkOutcome::outage:
      return "outage";
    case LinkOutcome::out_of_range:
      return "out_of_range";
    case LinkOutcome::over_max_partners:
      return "over_max_partners";
    case LinkOutcome::lost:
      return "lost";
    case LinkOutcome::over_budget:
      return "over_budget";
    case LinkOutcome::expired:
      return "expired";
  }
  return "unknown";
}

Offer make_offer(const FeatureMsg& msg, uint64_t payload_id) {
  Offer o;
  o.sender = msg.sender;
  o.capture_step = msg.step;
  o.sender_pose = msg.sender_pose;
  o.bytes = wire_bytes(msg);
  o.payload_id = payload_id;
  return o;
}

std::vector<Receiver> receivers_of(const WorldMsg& world) {
  std::vector<Receiver> out;
  for (const auto& v : world.vehicles) {
    if (v.is_cav) out.push_back(Receiver{v.id, v.pose});
  }
  return out;
}

ConnectivityModel::ConnectivityModel(ConnectivityConfig config, uint64_t seed)
    : config_(std::move(config)), seed_(seed) {
  check_connectivity(config_, "connectivity model");
}

void ConnectivityModel::submit(const Offer& offer) {
  queue_.emplace(offer.capture_step + int64_t(config_.latency_steps), offer);
}

double ConnectivityModel::uniform(const std::string& sender, const std::string& receiver,
                                  int64_t step, uint64_t purpose) const {
  return detail::link_uniform(seed_, sender, receiver, step, purpose);
}

bool ConnectivityModel::offline(const std::string& cav, const WirePose& pose, int64_t step) const {
  for (const Outage& o : config_.outages) {
    if (step < o.begin_step || step >= o.end_step) continue;
    if (o.is_area) {
      if (pose.x_m >= o.xmin_m && pose.x_m <= o.xmax_m && pose.y_m >= o.ymin_m &&
          pose.y_m <= o.ymax_m) {
        return true;
      }
    } else if (o.cav == "*" || o.cav == cav) {
      return true;
    }
  }
  return false;
}

double ConnectivityModel::budget_ratio(uint64_t bytes) const {
  if (config_.budget_bytes_per_step == 0 || bytes <= config_.budget_bytes_per_step) return 1.0;
  return double(config_.budget_bytes_per_step) / double(bytes);
}

bool ConnectivityModel::link_lost(const std::string& sender, const std::string& receiver,
                                  int64_t step) {
  const LossConfig& l = config_.loss;
  switch (l.model) {
    case LossModel::none:
      return false;
    case LossModel::bernoulli:
      return uniform(sender, receiver, step, kBernoulli) < l.p;
    case LossModel::gilbert_elliott: {
      // State at step 0 is good; each later step makes one transition, drawn per step,
      // so the state at step t is the same whichever steps carried a message.
      auto it = ge_state_.try_emplace({sender, receiver}, int64_t(0), false).first;
      auto& [at_step, bad] = it->second;
      for (int64_t t = at_step + 1; t <= step; ++t) {
        const double u = uniform(sender, receiver, t, kGeTransition);
        bad = bad ? !(u < l.p_bad_to_good) : (u < l.p_good_to_bad);
      }
      at_step = std::max(at_step, step);
      const double loss_p = bad ? l.loss_bad : l.loss_good;
      return uniform(sender, receiver, step, kGeLoss) < loss_p;
    }
  }
  return false;
}

std::vector<LinkDecision> ConnectivityModel::deliver(int64_t step,
                                                     const std::vector<Receiver>& receivers) {
  if (step < last_step_) {
    throw Error("connectivity model", "deliver() step " + std::to_string(step) + " after step " +
                                          std::to_string(last_step_));
  }
  last_step_ = step;
  std::vector<Offer> due, expired;
  for (auto it = queue_.begin(); it != queue_.end() && it->first <= step;) {
    (it->first < step ? expired : due).push_back(it->second);
    it = queue_.erase(it);
  }

  std::vector<LinkDecision> out;
  for (const Receiver& r : receivers) {
    auto decide = [&](const Offer& o, LinkOutcome outcome, double dist, double fit = 1.0) {
      out.push_back(
          LinkDecision{o.sender, r.id, o.capture_step, step, o.payload_id, outcome, dist, fit});
    };
    for (const Offer& o : expired) {
      if (o.sender != r.id) decide(o, LinkOutcome::expired, distance_2d_m(o.sender_pose, r.pose));
    }
    std::vector<Candidate> cands;
    for (const Offer& o : due) {
      if (o.sender != r.id) cands.push_back({&o, distance_2d_m(o.sender_pose, r.pose)});
    }
    std::stable_sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
      if (a.distance_m != b.distance_m) return a.distance_m < b.distance_m;
      return a.offer->sender < b.offer->sender;
    });
    const bool receiver_off = offline(r.id, r.pose, step);
    std::set<std::string> partners;
    std::map<std::string, uint64_t> link_bytes;
    for (const Candidate& c : cands) {
      const Offer& o = *c.offer;
      if (receiver_off || offline(o.sender, o.sender_pose, o.capture_step)) {
        decide(o, LinkOutcome::outage, c.distance_m);
        continue;
      }
      if (c.distance_m > config_.range_m) {
        decide(o, LinkOutcome::out_of_range, c.distance_m);
        continue;
      }
      // Candidates are nearest first, so the first max_partners distinct senders win.
      if (!partners.count(o.sender)) {
        if (partners.size() >= config_.max_partners) {
          decide(o, LinkOutcome::over_max_partners, c.distance_m);
          continue;
        }
        partners.insert(o.sender);
      }
      if (config_.budget_bytes_per_step > 0) {
        uint64_t& used = link_bytes[o.sender];
        if (used + o.bytes > config_.budget_bytes_per_step) {
          const double left = double(config_.budget_bytes_per_step - used);
          decide(o, LinkOutcome::over_budget, c.distance_m, o.bytes ? left / double(o.bytes) : 1.0);
          continue;
        }
        used += o.bytes;
      }
      if (link_lost(o.sender, r.id, o.capture_step)) {
        decide(o, LinkOutcome::lost, c.distance_m);
        continue;
      }
      decide(o, LinkOutcome::delivered, c.distance_m);
    }
  }
  return out;
}

}  // namespace coopsim::comm
