#include "run_scoring.hpp"

#include <cmath>

#include "coopsim/agent/agent_wire.hpp"
#include "coopsim/common/bev_grid.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/server/ground_truth.hpp"

namespace coopsim::jobs {

using namespace coopsim::agent;  // jobs compose the per-CAV runtime

namespace {
nlohmann::json ap_json(const server::ApResult& a) {
  nlohmann::json j = {{"defined", a.defined}, {"value", a.value}, {"num_gt", a.num_gt},
                      {"tp", a.num_tp},       {"fp", a.num_fp},   {"ignored", a.num_ignored}};
  if (!a.defined) j["reason"] = a.reason;
  return j;
}

}  // namespace

std::vector<server::GtBox> ground_truth(const sim_bridge::WorldState& world,
                                        const std::string& self, const Pose& sensor,
                                        const std::set<std::string>& visible_ids) {
  std::vector<server::GtVehicle> vehicles;
  vehicles.reserve(world.vehicles.size());
  for (const sim_bridge::VehicleState& v : world.vehicles) vehicles.push_back({v.id, v.box});
  return server::step_ground_truth(vehicles, self, sensor, visible_ids);
}

RunScorer::RunScorer(const sim_bridge::StaticWorld& world, const sim_bridge::SegConfig& seg)
    : world_(world), seg_(seg) {}

nlohmann::json RunScorer::add(const comm::PerceptionMsg& msg, const Pose& sensor,
                              const sim_bridge::WorldState& world,
                              const std::set<std::string>& visible_ids,
                              server::SegCounts* seg_counts) {
  const std::vector<BevBox> preds = from_wire(msg.boxes);
  const server::FrameCounts fc =
      det_.add_frame(preds, ground_truth(world, msg.agent, sensor, visible_ids));
  std::vector<VehicleBox> boxes;
  for (const auto& v : world.vehicles) boxes.push_back(v.box);
  const sim_bridge::SegMasks gt = sim_bridge::render_seg_masks(world_, sensor, boxes, seg_);
  nlohmann::json seg = nlohmann::json::object();
  for (const comm::SegmentationRle& rle : msg.segmentation) {
    const std::vector<std::uint8_t> pred = decode_rle(rle);  // validated sizes
    const sim_bridge::BevMask* mask = nullptr;
    const auto cls = static_cast<SegClass>(rle.class_id);
    if (cls == SegClass::kVehicle) {
      mask = &gt.vehicle;
    } else if (cls == SegClass::kRoad) {
      mask = &gt.road;
    } else if (cls == SegClass::kLane) {
      mask = &gt.lane;
    } else {
      continue;
    }
    if (static_cast<int>(rle.rows) != mask->grid.rows() ||
        static_cast<int>(rle.cols) != mask->grid.cols())
      throw Error("perception of " + msg.agent, "segmentation grid does not match the scorer's");
    seg_acc_.add(cls, pred, mask->cells);
    std::uint64_t inter = 0, uni = 0;
    for (size_t i = 0; i < pred.size(); ++i) {
      inter += (pred[i] && mask->cells[i]) ? 1 : 0;
      uni += (pred[i] || mask->cells[i]) ? 1 : 0;
    }
    seg[seg_class_name(cls)] = uni ? static_cast<double>(inter) / uni : 0.0;
    if (seg_counts) {
      seg_counts->intersection_px[scored_index(cls)] = inter;
      seg_counts->union_px[scored_index(cls)] = uni;
    }
  }
  return {{"predictions", fc.predictions},
          {"gt_visible", fc.gt_visible},
          {"gt_invisible", fc.gt_invisible},
          {"tp50", fc.tp[0]},
          {"fp50", fc.fp[0]},
          {"tp70", fc.tp[1]},
          {"fp70", fc.fp[1]},
          {"seg_iou", seg}};
}

void RunScorer::add_safety(const sim_bridge::WorldState& world, double step_s,
                           double corridor_half_width_m) {
  for (const sim_bridge::Collision& c : world.collisions) {
    ++collisions_;
    const auto* a = world.find(c.collider);
    const auto* b = world.find(c.victim);
    const bool cav = (a && a->is_cav) || (b && b->is_cav);
    if (cav) ++cav_collisions_;
    collision_list_.push_back({{"step", world.step},
                               {"collider", c.collider},
                               {"victim", c.victim},
                               {"type", c.type},
                               {"cav", cav},
                               {"collider_speed_mps", c.collider_speed_mps}});
  }
  for (const sim_bridge::VehicleState& v : world.vehicles) {
    if (!v.is_cav) continue;
    speed_sum_ += v.speed_mps;
    ++speed_n_;
    auto it = last_speed_.find(v.id);
    if (it != last_speed_.end() && (it->second - v.speed_mps) / step_s > 4.0) ++hard_brakes_;
    last_speed_[v.id] = v.speed_mps;
    // Time to collision with the nearest vehicle ahead in the corridor (ground truth).
    double best_gap = 1e9, lead_speed = 0.0;
    for (const sim_bridge::VehicleState& o : world.vehicles) {
      if (o.id == v.id) continue;
      const BevBox b = to_sensor_box(o.box, v.box.pose);
      if (b.x_m <= 0.0 || std::abs(b.y_m) >= corridor_half_width_m) continue;
      const double gap = b.x_m - 0.5 * b.length_m - 0.5 * v.box.length_m;
      if (gap < best_gap) {
        best_gap = gap;
        lead_speed = o.speed_mps * std::cos(b.yaw_rad);
      }
    }
    const double closing = v.speed_mps - lead_speed;
    if (best_gap < 1e9 && closing > 0.1) {
      const double ttc = std::max(0.0, best_gap) / closing;
      if (min_ttc_s_ < 0 || ttc < min_ttc_s_) min_ttc_s_ = ttc;
    }
  }
}

nlohmann::json RunScorer::summary() const {
  nlohmann::json seg = nlohmann::json::object();
  for (const SegClass c : kScoredSegClasses) {
    const server::SegIouResult r = seg_acc_.result(c);
    seg[seg_class_name(c)] = {{"defined", r.defined}, {"iou", r.iou}, {"frames", r.frames}};
  }
  // With no CAV-step scored there is no ground truth either: say the first cause.
  auto ap_of = [&](double iou) {
    nlohmann::json j = ap_json(det_.ap(iou));
    if (!j["defined"].get<bool>() && det_.frames() == 0) j["reason"] = "no CAV-step scored";
    return j;
  };
  return {{"ap50", ap_of(0.5)},
          {"ap70", ap_of(0.7)},
          {"frames_scored", det_.frames()},
          {"seg_iou", seg},
          {"safety",
           {{"collisions", collisions_},
            {"cav_collisions", cav_collisions_},
            {"collision_list", collision_list_},
            {"hard_brakes", hard_brakes_},
            {"min_ttc_s", min_ttc_s_ < 0 ? nlohmann::json(nullptr) : nlohmann::json(min_ttc_s_)},
            {"mean_cav_speed_mps", speed_n_ ? speed_sum_ / speed_n_ : 0.0}}}};
}

}  // namespace coopsim::jobs
