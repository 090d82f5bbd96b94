#include "run_bev_frame.hpp"

#include "coopsim/agent/agent_wire.hpp"
#include "coopsim/common/seg_class.hpp"
#include "coopsim/core_model/bev.hpp"
#include "coopsim/sim_bridge/seg_masks.hpp"

namespace coopsim::jobs {

using namespace coopsim::agent;  // jobs compose the per-CAV runtime

namespace {

constexpr double kPxPerM = 10.0;

// Road and lane markings of the map around the ego, one cell per picture pixel.
void add_map(BevPicture& pic, const sim_bridge::StaticWorld& world, const Pose& sensor) {
  sim_bridge::SegConfig seg;
  seg.extent_m = pic.area.x_max_m - pic.area.x_min_m;
  seg.size_px = static_cast<int>(std::lround(seg.extent_m * pic.px_per_m));
  const sim_bridge::SegMasks m = sim_bridge::render_seg_masks(world, sensor, {}, seg);
  pic.map_grid = m.road.grid;
  pic.map_labels.assign(m.road.cells.size(), seg_label(SegClass::kBackground));
  for (size_t c = 0; c < m.road.cells.size(); ++c) {
    if (m.road.cells[c]) pic.map_labels[c] = seg_label(SegClass::kRoad);
    if (m.lane.cells[c]) pic.map_labels[c] = seg_label(SegClass::kLane);
  }
}

}  // namespace

BevPicture bev_picture_of(const comm::PerceptionMsg& pm, const BevFrameSource& src,
                          const AgentContext& ctx, double step_s, std::vector<server::GtBox> gt) {
  BevPicture pic;
  pic.area = ctx.model.bev.grid;
  pic.px_per_m = kPxPerM;
  pic.ego_id = pm.agent;
  pic.step = pm.step;
  pic.sim_time_s = static_cast<double>(pm.step) * step_s;
  pic.method = core_model::method_name(ctx.model.method);
  pic.comm_range_m = ctx.connectivity.range_m;
  pic.gt = std::move(gt);
  pic.predicted = from_wire(pm.boxes);
  const auto ego = src.slot->find(pm.agent);
  if (ego == src.slot->end()) return pic;
  const size_t i = ego->second;
  const Pose& sensor = (*src.sensor_poses)[i];
  pic.ego_cloud = &(*src.clouds)[i];
  for (const std::string& sender : pm.partners_used) {
    const auto p = src.slot->find(sender);
    if (p == src.slot->end() || sender == pm.agent) continue;  // left the world this step
    const Pose& partner = (*src.sensor_poses)[p->second];
    pic.partners.push_back({sender,
                            core_model::transform_cloud((*src.clouds)[p->second], partner, sensor),
                            world_to_ego(sensor, partner.x_m, partner.y_m)});
  }
  if (src.world) add_map(pic, *src.world, sensor);
  return pic;
}

}  // namespace coopsim::jobs
