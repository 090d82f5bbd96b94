#include "run_options.hpp"

#include "coopsim/comm/connectivity_config.hpp"
#include "coopsim/common/partners.hpp"
#include "coopsim/core_model/config.hpp"

namespace coopsim::cli {

CLI::Option* add_dds_options(CLI::App* sub, agent::RunConfig& c) {
  CLI::Option* domain = sub->add_option("--domain", c.domain_id, "DDS domain id (0..232)");
  sub->add_option("--domain-tag", c.domain_tag,
                  "DDS discovery tag (only equal tags match; an embedded run without one "
                  "gets a unique tag, printed in its summary)");
  sub->add_option("--dds-interface", c.dds_interface,
                  "network interface for DDS (default lo; \"\": Cyclone's choice)")
      ->capture_default_str();
  sub->add_option("--dds-peers", c.dds_peers,
                  "unicast discovery peers, comma separated (turns DDS multicast off)")
      ->delimiter(',');
  sub->add_option("--dds-security", c.dds_security,
                  "DDS Security with a `coopsim pki init` folder (authentication, access "
                  "control, encryption; identity: run, bridge or the agent's CAV)");
  return domain;
}

void add_perception_options(CLI::App* sub, agent::RunConfig& c) {
  sub->add_option("--method", c.method, "fusion method")
      ->check(CLI::IsMember(core_model::method_names()))
      ->capture_default_str();
  sub->add_option("--comm-range", c.comm_range_m,
                  "communication range in m (default: the manifest's, else " +
                      std::to_string(static_cast<int>(PartnerRule::kDefaultRangeM)) + ")");
  sub->add_option("--loss", c.loss_p, "Bernoulli message loss probability");
  sub->add_option("--latency", c.latency_steps, "latency in steps");
  sub->add_option("--budget", c.budget_bytes, "per-link byte budget per step (0: none)");
  sub->add_option("--budget-policy", c.budget_policy, "what a message over --budget does")
      ->check(CLI::IsMember(comm::budget_policy_names()));
  sub->add_option("--lidar", c.lidar_preset, "lidar preset override (hdl64, vlp32)");
  sub->add_option("--azimuth-steps", c.azimuth_steps, "rays per beam override");
}

}  // namespace coopsim::cli
