#pragma once
// The bridge side of the lockstep over DDS, shared by the embedded run and the
// distributed bridge: publish the world of a step on coopsim_world, wait until every
// live agent reported coopsim_ready for that step or the timeout passes (a slow or dead
// agent is reported, never waited for forever), then take the step's coopsim_control.
// An agent that missed kLostAfterMisses barriers in a row counts as lost: it is still
// reported each step, but the barrier no longer waits for it (a killed agent process
// would otherwise cost every remaining step the full timeout). Any ready it sends
// again, for whatever step, makes it waited for from the next step on.
#include <cstdint>
#include <map>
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
  static constexpr int kLostAfterMisses = 3;

  LockstepBarrier(comm::Participant& dds, int ready_timeout_ms);

  // Waits until `n` readers (agent processes) subscribed to coopsim_world.
  bool wait_for_agents(std::uint32_t n, int timeout_ms);
  void publish_world(const comm::WorldMsg& w);  // to_world_msg() plus the run fields
  // The agents of `expected` that did not report ready for `step` in time.
  std::vector<std::string> wait_ready(std::int64_t step, const std::set<std::string>& expected);
  // Agents not waited for at the next barrier (lost, see above).
  std::set<std::string> lost_agents() const;
  // The valid control messages of `step` from `agents` (last one per agent wins).
  std::vector<comm::ControlMsg> take_controls(std::int64_t step,
                                              const std::set<std::string>& agents);
  const comm::DropCounters& ready_drops() const { return ready_in_.drops(); }

 private:
  int ready_timeout_ms_;
  std::map<std::string, int> missed_in_a_row_;
  comm::Writer<comm::WorldMsg> world_out_;
  comm::Inbox<comm::ReadyMsg> ready_in_;
  comm::Inbox<comm::ControlMsg> control_in_;
};

}  // namespace coopsim::agent
