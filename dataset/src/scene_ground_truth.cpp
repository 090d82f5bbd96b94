// The scene ground-truth rule (see scene_ground_truth.hpp).
#include "coopsim/dataset/scene_ground_truth.hpp"

#include <map>

#include "coopsim/common/error.hpp"

namespace coopsim::dataset {

std::vector<SceneTarget> scene_ground_truth(const FrameRecord& ego,
                                            const std::vector<const FrameRecord*>& partners) {
  std::map<std::int64_t, SceneTarget> by_id;
  auto add = [&](const FrameRecord& r) {
    for (const ObjectRecord& o : r.objects) {
      if (o.id == ego.cav_id) continue;  // a partner lists the ego as a vehicle
      auto it = by_id.find(o.id);
      if (it == by_id.end())
        by_id.emplace(o.id, SceneTarget{o.id, to_ego_box(o, ego.lidar_pose), o.visible()});
      else
        it->second.visible = it->second.visible || o.visible();
    }
  };
  add(ego);
  for (const FrameRecord* p : partners) {
    if (!p) throw Error("scene_ground_truth", "null partner record");
    add(*p);
  }
  std::vector<SceneTarget> out;
  out.reserve(by_id.size());
  for (auto& [id, t] : by_id) out.push_back(std::move(t));
  return out;
}

}  // namespace coopsim::dataset
