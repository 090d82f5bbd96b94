#pragma once
// Configuration of the connectivity model (connectivity.hpp): the `connectivity` block
// of a scenario manifest. Defaults (OPV2V) and limits live here, once.
//
//   range_m: 70                    # sender pose at capture to receiver pose at use
//   max_partners: 4                # nearest first
//   loss: {model: none|bernoulli|gilbert_elliott, p: 0.1,
//          p_good_to_bad: 0.05, p_bad_to_good: 0.25, loss_good: 0.0, loss_bad: 1.0}
//   latency_steps: 0               # captured at t, delivered at t + latency_steps
//   budget_bytes_per_step: 0       # per link; 0 = unlimited
//   budget_policy: drop            # drop | lower_ratio
//   outages:                       # half-open windows [begin_step, end_step)
//     - {cav: cav_3, begin_step: 100, end_step: 200}     # "*" = every CAV
//     - {area: [xmin, ymin, xmax, ymax], begin_step: 0, end_step: 50}
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coopsim/common/partners.hpp"
#include "coopsim/common/yaml_config.hpp"

namespace coopsim::comm {

enum class LossModel : uint8_t { none, bernoulli, gilbert_elliott };
enum class BudgetPolicy : uint8_t { drop, lower_ratio };

// The one string table of each enum (manifests, the CLI, summaries).
const char* to_string(LossModel m);
const char* to_string(BudgetPolicy p);
const std::vector<std::string>& loss_model_names();     // none, bernoulli, gilbert_elliott
const std::vector<std::string>& budget_policy_names();  // drop, lower_ratio
// Parse one name; nullopt when unknown (the caller names its source in the error).
std::optional<LossModel> parse_loss_model(const std::string& name);
std::optional<BudgetPolicy> parse_budget_policy(const std::string& name);
// "a | b | c", for those errors.
std::string choices(const std::vector<std::string>& names);

struct LossConfig {
  LossModel model = LossModel::none;
  double p = 0.0;              // bernoulli: loss probability per message
  double p_good_to_bad = 0.0;  // gilbert_elliott: per-step transition probabilities
  double p_bad_to_good = 1.0;
  double loss_good = 0.0;  // loss probability in each state
  double loss_bad = 1.0;
};

struct Outage {
  // Exactly one of: a CAV id ("*" = all CAVs), or an area in world metres.
  std::string cav;
  bool is_area = false;
  double xmin_m = 0, ymin_m = 0, xmax_m = 0, ymax_m = 0;
  int64_t begin_step = 0, end_step = 0;  // [begin, end)
};

struct ConnectivityConfig {
  double range_m = PartnerRule::kDefaultRangeM;  // common/partners.hpp
  uint32_t max_partners = PartnerRule::kDefaultMaxPartners;
  LossConfig loss;
  uint32_t latency_steps = 0;          // [0, 1000]
  uint64_t budget_bytes_per_step = 0;  // 0 = unlimited
  BudgetPolicy budget_policy = BudgetPolicy::drop;
  std::vector<Outage> outages;
};

// Reads the block `reader` points at (unknown keys and out-of-range values are errors
// naming the file and key); calls reader.finish().
ConnectivityConfig load_connectivity(YamlReader& reader);

// Command-line overrides (`--range`, `--loss`, `--latency`, `--budget`): a loss
// override means Bernoulli loss with that p. Checked with the same limits; `where`
// names the option source in errors.
struct ConnectivityOverrides {
  std::optional<double> range_m, loss_p;
  std::optional<uint32_t> latency_steps;
  std::optional<uint64_t> budget_bytes_per_step;
};
void apply_overrides(ConnectivityConfig& config, const ConnectivityOverrides& o,
                     const std::string& where);

// Throws coopsim::Error naming `where` when a value is outside its limits.
void check_connectivity(const ConnectivityConfig& config, const std::string& where);

}  // namespace coopsim::comm
