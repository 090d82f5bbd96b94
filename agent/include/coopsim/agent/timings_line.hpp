#pragma once
// The message fields of a timings.jsonl line, the same in an embedded run and in a
// `coopsim agent` process: the partners' messages this agent expected at the step (every
// other CAV's) and how many arrived before its gather deadline, and the DDS arrival
// latency (ms) of each feature sample it received since the last step
// (comm/arrival_latency.hpp). `coopsim stress` reads them.
#include <nlohmann/json.hpp>

#include "coopsim/agent/agent_runtime.hpp"

namespace coopsim::agent {

inline void add_message_fields(nlohmann::json& line, const AgentStepResult& r) {
  line["partner_msgs_expected"] = r.expected;
  line["partner_msgs_arrived"] = r.arrived;
  if (!r.dds_latency_ms.empty()) line["dds_latency_ms"] = r.dds_latency_ms;
}

}  // namespace coopsim::agent
