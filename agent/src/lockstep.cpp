#include "coopsim/agent/lockstep.hpp"

#include <chrono>
#include <map>

#include "coopsim/agent/agent_wire.hpp"

namespace coopsim::agent {

comm::WorldMsg to_world_msg(const sim_bridge::WorldState& w) {
  comm::WorldMsg m;
  m.step = w.step;
  m.sim_time_s = w.sim_time_s;
  m.vehicles.reserve(w.vehicles.size());
  for (const auto& v : w.vehicles)
    m.vehicles.push_back(comm::VehicleState{v.id, v.type_id, to_wire(v.box.pose), v.speed_mps,
                                            v.box.length_m, v.box.width_m, v.box.height_m,
                                            v.is_cav});
  return m;
}

LockstepBarrier::LockstepBarrier(comm::Participant& dds, int ready_timeout_ms)
    : ready_timeout_ms_(ready_timeout_ms),
      world_out_(dds, "bridge"),  // the partition only the bridge may publish in
      ready_in_(dds, {}, "bridge"),
      control_in_(dds, {}, "bridge") {}

bool LockstepBarrier::wait_for_agents(std::uint32_t n, int timeout_ms) {
  return world_out_.wait_for_readers(n, std::chrono::milliseconds(timeout_ms));
}

void LockstepBarrier::publish_world(const comm::WorldMsg& w) {
  world_out_.write(w);
}

std::set<std::string> LockstepBarrier::lost_agents() const {
  std::set<std::string> lost;
  for (const auto& [id, missed] : missed_in_a_row_)
    if (missed >= kLostAfterMisses) lost.insert(id);
  return lost;
}

std::vector<std::string> LockstepBarrier::wait_ready(std::int64_t step,
                                                     const std::set<std::string>& expected) {
  using Clock = std::chrono::steady_clock;
  const comm::ValidationContext ctx{step, &expected};
  const std::set<std::string> lost = lost_agents();
  std::set<std::string> ready, heard;
  size_t awaited = 0;  // expected agents that are not lost: the barrier waits for these
  for (const auto& id : expected) awaited += lost.count(id) ? 0 : 1;
  const auto deadline = Clock::now() + std::chrono::milliseconds(ready_timeout_ms_);
  std::vector<comm::ReadyMsg> got;
  while (true) {
    got.clear();
    ready_in_.take_valid(ctx, got);
    for (const auto& r : got) {
      heard.insert(r.agent);
      if (r.step == step) ready.insert(r.agent);
    }
    size_t awaited_ready = 0;
    for (const auto& id : ready) awaited_ready += lost.count(id) ? 0 : 1;
    if (ready.size() >= expected.size() || awaited_ready >= awaited) break;
    const auto now = Clock::now();
    if (now >= deadline) break;
    ready_in_.wait(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now));
  }
  std::vector<std::string> late;
  for (const auto& id : expected) {
    if (ready.count(id)) {
      missed_in_a_row_.erase(id);
      continue;
    }
    late.push_back(id);
    // A ready for an older step: alive but behind, so waited for again next step.
    missed_in_a_row_[id] = heard.count(id) ? 1 : missed_in_a_row_[id] + 1;
  }
  return late;
}

std::vector<comm::ControlMsg> LockstepBarrier::take_controls(std::int64_t step,
                                                             const std::set<std::string>& agents) {
  std::vector<comm::ControlMsg> got;
  control_in_.take_valid(comm::ValidationContext{step, &agents}, got);
  std::map<std::string, comm::ControlMsg> last;
  for (auto& c : got)
    if (c.step == step) last[c.agent] = c;
  std::vector<comm::ControlMsg> out;
  for (auto& [id, c] : last) out.push_back(c);
  return out;
}

}  // namespace coopsim::agent
