#pragma once
// Which vehicles are CAVs (connected, automated, run by coopsim), decided once per
// vehicle when it first departs, following the manifest's CavSelection:
//   kIds:   exactly the listed ids;
//   kRate:  a vehicle is a CAV when hash(id, seed) / 2^64 < rate. The hash (FNV-1a
//           64 then a splitmix64 finaliser) depends only on the id and the seed, so
//           the choice is the same in every run and every order of departures;
//   kCount: the first `count` vehicles to depart (SUMO's departure order, which is
//           itself deterministic for a fixed --seed);
//   kNearest: not at departure but once, at a step: the anchor and its count - 1
//           nearest vehicles (2D distance, ties by id), see pick_nearest().
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/common/geometry.hpp"

#include "coopsim/sim_bridge/scenario_manifest.hpp"

namespace coopsim::sim_bridge {

// Deterministic hash of (id, seed) mapped to [0, 1).
double cav_hash_unit(const std::string& id, std::uint64_t seed);

class CavSelector {
 public:
  explicit CavSelector(CavSelection selection) : selection_(std::move(selection)) {}
  // Call exactly once per vehicle, at its departure.
  bool on_departure(const std::string& id);
  int selected() const { return selected_; }

  // kNearest. `ids`/`positions`: the vehicles on the road at `step`, in SUMO's order.
  // Returns the CAVs once (at the first step >= at_step with the anchor on the road),
  // and nothing on every other call.
  std::vector<std::string> pick_nearest(std::int64_t step, const std::vector<std::string>& ids,
                                        const std::vector<Vec2>& positions);
  bool picks_later() const { return selection_.mode == CavMode::kNearest && !picked_; }

 private:
  CavSelection selection_;
  int selected_ = 0;
  std::string first_departed_;  // kNearest's default anchor
  bool picked_ = false;
};

}  // namespace coopsim::sim_bridge
