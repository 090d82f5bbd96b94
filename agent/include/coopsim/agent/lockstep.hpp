#pragma once
// The bridge side of the lockstep over DDS, shared by the embedded run and the
// distributed bridge: publish the world of a step on coopsim_world, wait until every
// live agent reported coopsim_ready for that step or the timeout passes (a slow or dead
// agent is reported, never waited for forever), then take the step's coopsim_control.
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "coopsim/comm/endpoint.hpp"
#include "coopsim/comm/inbox.hpp"
#include "coopsim/sim_bridge/world_state.hpp"

namespace coopsim::agent {

comm::WorldMsg to_world_msg(const sim_bridge::WorldState& w);

class LockstepBarrier {
 public:
  LockstepBarrier(comm::Participant& dds, int ready_timeout_ms);

  // Waits until `n` readers (agent processes) subscribed to coopsim_world.
  bool wait_for_agents(std::uint32_t n, int timeout_ms);
  void publish_world(const comm::WorldMsg& w);  // to_world_msg() plus the run fields
  // The agents of `expected` that did not report ready for `step` in time.
  std::vector<std::string> wait_ready(std::int64_t step, const std::set<std::string>& expected);
  // The valid control messages of `step` from `agents` (last one per agent wins).
  std::vector<comm::ControlMsg> take_controls(std::int64_t step,
                                              const std::set<std::string>& agents);
  const comm::DropCounters& ready_drops() const { return ready_in_.drops(); }

 private:
  int ready_timeout_ms_;
  comm::Writer<comm::WorldMsg> world_out_;
  comm::Inbox<comm::ReadyMsg> ready_in_;
  comm::Inbox<comm::ControlMsg> control_in_;
};

}  // namespace coopsim::agent
