#include "coopsim/server/bucket.hpp"

#include <algorithm>

namespace coopsim::server {

namespace {

std::string capped(int value, int cap) {
  return value >= cap ? std::to_string(cap) + "+" : std::to_string(value);
}

std::string loss_label(double rate) {
  if (rate < 0.1) return "[0,0.1)";
  if (rate < 0.3) return "[0.1,0.3)";
  if (rate < 0.5) return "[0.3,0.5)";
  return "[0.5,1]";
}

std::string distance_label(const ConnectivityCondition& c) {
  if (c.partners_heard == 0) return "none";
  const double d = c.mean_partner_distance_m;
  if (d < 20.0) return "[0,20)";
  if (d < 40.0) return "[20,40)";
  if (d < 70.0) return "[40,70)";
  return "70+";
}

}  // namespace

std::vector<BucketKey> buckets_of(const ConnectivityCondition& c) {
  return {{"all", "all"},
          {"partners", capped(c.partners_heard, 7)},
          {"loss", loss_label(c.loss_rate_observed)},
          {"latency", capped(c.latency_steps, 5)},
          {"distance", distance_label(c)},
          {"outage", outage_window_name(c.outage)}};
}

}  // namespace coopsim::server
