// assemble_step(): the conversion from the wire (comm/ messages) to the server's
// StepRecord, with the same ground-truth rule as the embedded run's scorer
// (agent/src/run_scoring.cpp): every other vehicle of the world as a box in the CAV's
// sensor frame, z at the box centre above the sensor, visible when a lidar hit it.
#include <algorithm>
#include <map>

#include <nlohmann/json.hpp>

#include "coopsim/common/bev_grid.hpp"
#include "coopsim/server/dds_ingest.hpp"
#include "coopsim/server/ground_truth.hpp"

namespace coopsim::server {

namespace {

Pose pose_of(const comm::WirePose& p) {
  Pose out;
  out.x_m = p.x_m, out.y_m = p.y_m, out.z_m = p.z_m;
  out.yaw_rad = p.yaw_rad, out.pitch_rad = p.pitch_rad;
  return out;
}

std::vector<GtVehicle> gt_vehicles(const comm::WorldMsg& world) {
  std::vector<GtVehicle> out;
  for (const auto& v : world.vehicles) {
    GtVehicle g{v.id, {}};
    g.box.pose = pose_of(v.pose);
    g.box.length_m = v.length_m, g.box.width_m = v.width_m, g.box.height_m = v.height_m;
    out.push_back(std::move(g));
  }
  return out;
}

BevBox box_of(const comm::WireBox& w) {
  BevBox b;
  b.x_m = w.x_m, b.y_m = w.y_m, b.z_m = w.z_m;
  b.length_m = w.l_m, b.width_m = w.w_m, b.height_m = w.h_m;
  b.yaw_rad = w.yaw_rad;
  b.score = w.score;
  return b;
}

}  // namespace

StepRecord assemble_step(const comm::WorldMsg& world,
                         const std::vector<comm::PerceptionMsg>& perceptions) {
  std::map<std::string, const std::vector<std::string>*> seen;
  for (const auto& p : perceptions) seen[p.agent] = &p.visible_ids;
  std::map<std::string, const comm::VehicleState*> by_id;
  for (const auto& v : world.vehicles) by_id[v.id] = &v;
  std::map<std::string, const comm::PerceptionMsg*> by_agent;  // agent-id order
  for (const auto& p : perceptions)
    if (by_id.count(p.agent)) by_agent[p.agent] = &p;

  const std::vector<GtVehicle> vehicles = gt_vehicles(world);
  StepRecord r;
  r.step = world.step;
  r.sim_time_s = world.sim_time_s;
  for (const auto& [agent, p] : by_agent) {
    CavStep c;
    c.cav_id = agent;
    c.pose = pose_of(by_id.at(agent)->pose);
    c.gt = step_ground_truth(vehicles, agent, pose_of(p->sensor_pose),
                             scene_visible_ids(agent, p->partners_used, seen));
    for (const auto& b : p->boxes) c.boxes.push_back(box_of(b));
    c.partners_used = p->partners_used;
    c.condition.partners_heard = static_cast<int>(p->partners_used.size());
    c.bytes_in = p->bytes_in;
    c.bytes_out = p->bytes_out;
    // Features are one broadcast sample per step on DDS: one message of bytes_out.
    if (p->bytes_out > 0) c.sent.push_back(WireMessage{"all", p->bytes_out});
    for (const auto& t : p->timings) c.timings_ms[t.stage] = t.ms;
    r.cavs.push_back(std::move(c));
  }
  return r;
}

RunInfo run_info_of(const comm::WorldMsg& world, const std::string& source) {
  RunInfo info;
  info.scenario = world.scenario.empty() ? "unknown" : world.scenario;
  info.method = world.method.empty() ? "unknown" : world.method;
  info.config_json =
      nlohmann::json{{"seed", world.seed}, {"first_step", world.step}, {"source", source}}.dump();
  return info;
}

}  // namespace coopsim::server
