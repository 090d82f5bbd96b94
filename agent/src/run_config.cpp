#include "coopsim/agent/run_config.hpp"

#include "coopsim/comm/connectivity_config.hpp"
#include "coopsim/comm/participant.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/core_model/config.hpp"

namespace coopsim::agent {

void RunConfig::check() const {
  if (scenario.empty())
    throw UsageError("<scenario>", "a scenario manifest or .sumocfg is required");
  try {
    core_model::method_from_name(method);
  } catch (const Error& e) {
    throw UsageError("--method", e.what());
  }
  if (cavs && (*cavs < 1 || *cavs > 64)) throw UsageError("--cavs", "must be in [1, 64]");
  if (cav_rate && !(*cav_rate > 0.0 && *cav_rate <= 1.0))
    throw UsageError("--cav-rate", "must be in (0, 1]");
  if (cavs && cav_rate) throw UsageError("--cav-rate", "and --cavs both choose the CAVs: give one");
  if (steps && (*steps < 1 || *steps > 1000000)) throw UsageError("--steps", "must be in [1, 1e6]");
  if (threads < 1 || threads > 256) throw UsageError("--threads", "must be in [1, 256]");
  if (domain_id > 232) throw UsageError("--domain", "DDS domain ids are 0..232");
  for (const std::string& p : dds_peers)
    if (p.empty() || p.find_first_of("<>\"&' ") != std::string::npos)
      throw UsageError("--dds-peers", "invalid peer address '" + p + "'");
  if (dds_interface.find_first_of("<>\"&' ") != std::string::npos)
    throw UsageError("--dds-interface", "invalid interface name '" + dds_interface + "'");
  if (const std::string why = comm::network_interface_problem(dds_interface); !why.empty())
    throw UsageError("--dds-interface " + dds_interface, why);
  if (budget_policy && !comm::parse_budget_policy(*budget_policy))
    throw UsageError("--budget-policy", "must be " + comm::choices(comm::budget_policy_names()) +
                                            ", not '" + *budget_policy + "'");
  if (azimuth_steps && (*azimuth_steps < 1 || *azimuth_steps > 100000))
    throw UsageError("--azimuth-steps", "must be in [1, 100000]");
  if (gather_timeout_ms < 1 || gather_timeout_ms > 600000)
    throw UsageError("gather_timeout_ms", "must be in [1, 600000]");
  if (ready_timeout_ms < 1 || ready_timeout_ms > 600000)
    throw UsageError("ready_timeout_ms", "must be in [1, 600000]");
  if (png_frames < 0 || png_frames > 1000) throw UsageError("--png-frames", "must be in [0, 1000]");
  if (out_dir.empty()) throw UsageError("--out", "must not be empty");
  if (agent_processes < 0 || agent_processes > 64)
    throw UsageError("--agent-processes", "must be in [0, 64]");
  if (!(idle_timeout_s > 0.0) || idle_timeout_s > 3600.0)
    throw UsageError("--idle-timeout-s", "must be in (0, 3600]");
  if (!live_http.empty() && live_db.empty())
    throw UsageError("--http", "the live server needs a run store: give --db FILE too");
  planner.validate();
}

}  // namespace coopsim::agent
