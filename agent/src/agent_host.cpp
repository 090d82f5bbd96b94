#include "coopsim/agent/agent_host.hpp"

#include <oneapi/tbb/parallel_for.h>

#include <chrono>

#include "coopsim/agent/agent_wire.hpp"

namespace coopsim::agent {

namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

AgentHost::AgentHost(const sim_bridge::StaticWorld& world, const raycast::LidarConfig& lidar,
                     const AgentContext& ctx, comm::Participant& dds, int threads, double step_s)
    : ctx_(ctx),
      dds_(dds),
      lidar_(lidar),
      scene_(to_scene_input(world)),
      caster_(lidar),
      limits_(world),
      arena_(threads),
      step_s_(step_s) {}

void AgentHost::prepare(const std::vector<std::string>& ids) {
  for (const std::string& id : ids) {
    auto& a = agents_[id];
    if (!a) a = std::make_unique<CavAgent>(id, next_index_++, dds_, ctx_);
  }
}

bool AgentHost::flush(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool all = true;
  for (auto& [id, agent] : agents_) all = agent->flush(deadline) && all;
  return all;
}

void AgentHost::cast(const sim_bridge::WorldState& w, HostStep& s) {
  const auto t0 = std::chrono::steady_clock::now();
  // Instance ids over every vehicle in world order, so each process numbers alike and
  // the lidar noise (seeded by instance id) is the same wherever a CAV is hosted.
  scene_.set_vehicles(vehicle_instances(w, ids_));
  std::vector<raycast::SensorRequest> requests;
  for (const auto* v : s.cavs)
    requests.push_back({v->box, raycast::sweep_seed(ctx_.seed, ids_.id_of(v->id), w.step)});
  caster_.cast(scene_, requests, s.clouds);
  s.visible.clear();
  s.visible_by_cav.assign(s.clouds.size(), {});
  for (size_t i = 0; i < s.clouds.size(); ++i) {
    std::set<std::string> own;
    for (std::int32_t inst : s.clouds[i].instance)
      if (const std::string* id = ids_.sumo_id(inst)) own.insert(*id);
    s.visible.insert(own.begin(), own.end());
    s.visible_by_cav[i].assign(own.begin(), own.end());
  }
  s.raycast_ms = ms_since(t0);
}

void AgentHost::run(const sim_bridge::WorldState& w, const std::set<std::string>& all_cavs,
                    HostStep& s) {
  cast(w, s);
  std::set<std::string> hosted;
  for (const auto* v : s.cavs) hosted.insert(v->id);
  seen_.insert(hosted.begin(), hosted.end());
  for (auto it = agents_.begin(); it != agents_.end();)  // agents go with their CAV
    it = hosted.count(it->first) || !seen_.count(it->first) ? std::next(it) : agents_.erase(it);
  std::vector<CavAgent*> order;
  s.inputs.assign(s.cavs.size(), AgentStepInput{});
  for (size_t i = 0; i < s.cavs.size(); ++i) {
    const auto* v = s.cavs[i];
    auto& a = agents_[v->id];
    if (!a) a = std::make_unique<CavAgent>(v->id, next_index_++, dds_, ctx_);
    order.push_back(a.get());
    AgentStepInput& in = s.inputs[i];
    in.step = w.step;
    in.step_s = step_s_;
    in.sensor_pose = sensor_pose(v->box, lidar_);
    in.speed_mps = v->speed_mps;
    in.target_speed_mps = limits_.at({v->box.pose.x_m, v->box.pose.y_m});
    in.front_offset_m = 0.5 * v->box.length_m - lidar_.mount_x_m;
    in.own_box = v->box;
    in.cloud = &s.clouds[i];
    in.cavs = all_cavs;
    in.visible_ids = s.visible_by_cav[i];
  }
  s.results.assign(order.size(), AgentStepResult{});
  const int n = static_cast<int>(order.size());
  arena_.execute([&] {
    tbb::parallel_for(0, n, [&](int i) { order[i]->publish(s.inputs[i]); });
    tbb::parallel_for(0, n, [&](int i) { s.results[i] = order[i]->collaborate(s.inputs[i]); });
  });
}

sim_bridge::WorldState from_world_msg(const comm::WorldMsg& m) {
  sim_bridge::WorldState w;
  w.step = m.step;
  w.sim_time_s = m.sim_time_s;
  for (const comm::VehicleState& v : m.vehicles) {
    sim_bridge::VehicleState s;
    s.id = v.id;
    s.type_id = v.type;
    s.box.pose = from_wire(v.pose);
    s.box.length_m = v.length_m;
    s.box.width_m = v.width_m;
    s.box.height_m = v.height_m;
    s.speed_mps = v.speed_mps;
    s.is_cav = v.is_cav;
    w.vehicles.push_back(std::move(s));
  }
  return w;
}

}  // namespace coopsim::agent
