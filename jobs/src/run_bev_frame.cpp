#include "run_bev_frame.hpp"

#include "coopsim/agent/agent_wire.hpp"
#include "coopsim/core_model/bev.hpp"

namespace coopsim::jobs {

using namespace coopsim::agent;  // jobs compose the per-CAV runtime

BevPicture bev_picture_of(const comm::PerceptionMsg& pm, const BevFrameSource& src,
                          const BevGrid& grid, const BevGrid& seg_grid,
                          std::vector<server::GtBox> gt) {
  BevPicture pic;
  pic.grid = grid;
  pic.seg_grid = seg_grid;
  pic.ego_id = pm.agent;
  const auto ego = src.slot->find(pm.agent);
  if (ego == src.slot->end()) return pic;
  const size_t i = ego->second;
  pic.ego_cloud = &(*src.clouds)[i];
  for (const std::string& sender : pm.partners_used) {
    const auto p = src.slot->find(sender);
    if (p == src.slot->end() || sender == pm.agent) continue;  // left the world this step
    pic.partners.push_back({sender, core_model::transform_cloud((*src.clouds)[p->second],
                                                                (*src.sensor_poses)[p->second],
                                                                (*src.sensor_poses)[i])});
  }
  // One label per cell from the class masks; vehicle drawn over lane over road.
  const size_t cells = static_cast<size_t>(seg_grid.rows()) * seg_grid.cols();
  for (const std::uint8_t cls : {std::uint8_t{2}, std::uint8_t{3}, std::uint8_t{1}})
    for (const comm::SegmentationRle& rle : pm.segmentation) {
      if (rle.class_id != cls || static_cast<size_t>(rle.rows) * rle.cols != cells) continue;
      const std::vector<std::uint8_t> mask = decode_rle(rle);  // validated on receipt
      pic.seg_labels.resize(cells, 0);
      for (size_t c = 0; c < cells; ++c)
        if (mask[c]) pic.seg_labels[c] = cls;
    }
  pic.gt = std::move(gt);
  pic.predicted = from_wire(pm.boxes);
  return pic;
}

}  // namespace coopsim::jobs
