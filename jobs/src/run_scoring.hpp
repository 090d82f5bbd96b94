#pragma once
// The scorer of an embedded run: perception messages (as received over DDS) against
// ground truth in each CAV's sensor frame, plus the closed loop's safety record.
//   detection:    server::DetectionAccumulator, AP@0.5/0.7; a GT vehicle is visible when
//                 any CAV's lidar hit it this step (instance ids of the points).
//   segmentation: server::SegIouAccumulator per class against sim_bridge's seg masks
//                 on the model's mask grid (the agents report on that grid).
//   safety:       SUMO's collisions, hard brakes (CAV decel > hard_brake_mps2 between
//                 steps) and the minimum time-to-collision of a CAV to the vehicle
//                 ahead in its corridor (ground truth, closing speeds only).
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "coopsim/comm/messages.hpp"
#include "coopsim/server/ap_accumulator.hpp"
#include "coopsim/server/seg_iou.hpp"
#include "coopsim/server/step_record.hpp"
#include "coopsim/sim_bridge/seg_masks.hpp"
#include "coopsim/sim_bridge/world_state.hpp"

namespace coopsim::jobs {

// The ground truth of one CAV at one step, in its sensor frame: server's one rule
// (server/ground_truth.hpp) over the step's vehicles.
std::vector<server::GtBox> ground_truth(const sim_bridge::WorldState& world,
                                        const std::string& self, const Pose& sensor,
                                        const std::set<std::string>& visible_ids);

class RunScorer {
 public:
  RunScorer(const sim_bridge::StaticWorld& world, const sim_bridge::SegConfig& seg);

  // Scores one perception message (boxes and RLE masks) of CAV `msg.agent`; `seg`
  // (optional) receives the masks' |pred AND gt| / |pred OR gt| per class for the live
  // server's StepRecord.
  nlohmann::json add(const comm::PerceptionMsg& msg, const Pose& sensor,
                     const sim_bridge::WorldState& world, const std::set<std::string>& visible_ids,
                     server::SegCounts* seg = nullptr);
  // Safety record of one step; `speeds` are the CAVs' speeds this step.
  void add_safety(const sim_bridge::WorldState& world, double step_s, double corridor_half_width_m);

  server::ApResult ap(double iou) const { return det_.ap(iou); }
  std::size_t cav_steps_scored() const { return det_.frames(); }
  nlohmann::json summary() const;

 private:
  const sim_bridge::StaticWorld& world_;
  sim_bridge::SegConfig seg_;
  server::DetectionAccumulator det_{server::EvalArea{}, {0.5, 0.7}};
  server::SegIouAccumulator seg_acc_;
  std::map<std::string, double> last_speed_;
  std::int64_t hard_brakes_ = 0, collisions_ = 0, cav_collisions_ = 0;
  double min_ttc_s_ = -1.0;  // -1: never closing on anything
  nlohmann::json collision_list_ = nlohmann::json::array();
  double speed_sum_ = 0.0;
  std::int64_t speed_n_ = 0;
};

}  // namespace coopsim::jobs
