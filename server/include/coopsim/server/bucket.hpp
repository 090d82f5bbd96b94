#pragma once
// Connectivity buckets: which tables one CAV-step is counted in. Every CAV-step lands in
// "all/all" plus one label of each dimension, so the per-condition tables of a run are
// AP/IoU/bytes restricted to the steps that had that condition.
//
//   partners  partners heard, "0".."6", "7+" (OPV2V's cap is 7)
//   loss      observed loss rate: "[0,0.1)", "[0.1,0.3)", "[0.3,0.5)", "[0.5,1]"
//   latency   configured latency: "0".."4", "5+" steps
//   distance  mean distance to heard partners: "none" (no partner), "[0,20)",
//             "[20,40)", "[40,70)", "70+" m
//   outage    the scheduled outage window: "none", "before", "during", "after"
#include <string>
#include <vector>

#include "coopsim/server/step_record.hpp"

namespace coopsim::server {

struct BucketKey {
  std::string dimension, label;
  bool operator<(const BucketKey& o) const {
    return dimension != o.dimension ? dimension < o.dimension : label < o.label;
  }
  bool operator==(const BucketKey& o) const { return dimension == o.dimension && label == o.label; }
};

// The buckets of one CAV-step, "all" first.
std::vector<BucketKey> buckets_of(const ConnectivityCondition& c);

}  // namespace coopsim::server
