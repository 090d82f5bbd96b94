#pragma once
// The ground truth of an ego's scene: the one rule of training (core_model's
// DatasetSampleSource), offline evaluation (server's eval_runner) and, on sumo ids,
// live runs (server/ground_truth.hpp scene_visible_ids).
//
//   targets = every vehicle listed by the ego's record or by a record of a partner the
//             ego uses (its scene), the ego itself excluded, in the ego's lidar frame;
//   visible = the lidar of the ego or of one of those partners hit it
//             (visible_points != 0 in the ego's or a used partner's record).
//
// A vehicle that only a third CAV outside the scene saw is therefore not a visible
// target: no input of the ego's scene shows it, so no method can be asked to find it
// and training does not teach the network to hallucinate it. Invisible targets stay in
// the list (the scorer ignores them: neither true nor false positives). Which partners
// are used is common/partners.hpp's select_partners (range, cap), the same in training,
// evaluation and runs.
//
// On datasets written before per-CAV visibility (protocol `visibility: any_cav`) a
// record's count is any CAV's, so the rule degrades to the old "seen by any CAV".
#include <cstdint>
#include <vector>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/dataset/frame_record.hpp"

namespace coopsim::dataset {

struct SceneTarget {
  std::int64_t id = 0;
  BevBox box;  // ego lidar frame (to_ego_box), score 1
  bool visible = false;
};

// Targets in increasing id order. `partners` are the used partners' records of the
// same frame (null entries are refused with an Error).
std::vector<SceneTarget> scene_ground_truth(const FrameRecord& ego,
                                            const std::vector<const FrameRecord*>& partners);

}  // namespace coopsim::dataset
