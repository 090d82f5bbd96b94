#include "coopsim/comm/connectivity_config.hpp"

#include "coopsim/common/error.hpp"

namespace coopsim::comm {

namespace {

constexpr double kMaxRangeM = PartnerRule::kMaxRangeM;
constexpr uint32_t kMaxPartners = PartnerRule::kMaxPartners, kMaxLatencySteps = 1000;

constexpr int64_t kMaxStep = int64_t(1) << 40;

void load_loss(YamlReader r, LossConfig& loss) {
  std::string model = to_string(LossModel::none);
  r.get("model", model);
  if (const auto m = parse_loss_model(model)) {
    loss.model = *m;
  } else {
    r.fail("model", "unknown loss model '" + model + "' (" + choices(loss_model_names()) + ")");
  }
  r.get("p", loss.p, 0.0, 1.0);
  r.get("p_good_to_bad", loss.p_good_to_bad, 0.0, 1.0);
  r.get("p_bad_to_good", loss.p_bad_to_good, 0.0, 1.0);
  r.get("loss_good", loss.loss_good, 0.0, 1.0);
  r.get("loss_bad", loss.loss_bad, 0.0, 1.0);
  r.finish();
}

Outage load_outage(YamlReader r) {
  Outage o;
  const bool has_cav = r.has("cav"), has_area = r.has("area");
  if (has_cav == has_area) r.fail("cav", "an outage needs exactly one of 'cav' or 'area'");
  if (has_cav) {
    r.get("cav", o.cav);
    if (o.cav.empty()) r.fail("cav", "empty CAV id");
  } else {
    r.mark_seen("area");
    const YAML::Node a = r.node()["area"];
    if (!a.IsSequence() || a.size() != 4) r.fail("area", "expected [xmin, ymin, xmax, ymax]");
    try {
      o.xmin_m = a[0].as<double>();
      o.ymin_m = a[1].as<double>();
      o.xmax_m = a[2].as<double>();
      o.ymax_m = a[3].as<double>();
    } catch (const YAML::Exception&) {
      r.fail("area", "expected four numbers");
    }
    if (!(o.xmin_m < o.xmax_m) || !(o.ymin_m < o.ymax_m)) {
      r.fail("area", "needs xmin < xmax and ymin < ymax");
    }
    o.is_area = true;
  }
  r.require("begin_step", o.begin_step);
  r.require("end_step", o.end_step);
  if (o.begin_step < 0 || o.begin_step > kMaxStep) r.fail("begin_step", "must be >= 0");
  if (o.end_step <= o.begin_step) r.fail("end_step", "must be greater than begin_step");
  r.finish();
  return o;
}

}  // namespace

const char* to_string(LossModel m) {
  switch (m) {
    case LossModel::none:
      return "none";
    case LossModel::bernoulli:
      return "bernoulli";
    case LossModel::gilbert_elliott:
      return "gilbert_elliott";
  }
  return "none";
}

const char* to_string(BudgetPolicy p) {
  return p == BudgetPolicy::lower_ratio ? "lower_ratio" : "drop";
}

const std::vector<std::string>& loss_model_names() {
  static const std::vector<std::string> names = {to_string(LossModel::none),
                                                 to_string(LossModel::bernoulli),
                                                 to_string(LossModel::gilbert_elliott)};
  return names;
}

const std::vector<std::string>& budget_policy_names() {
  static const std::vector<std::string> names = {to_string(BudgetPolicy::drop),
                                                 to_string(BudgetPolicy::lower_ratio)};
  return names;
}

std::string choices(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : " | ") + n;
  return s;
}

std::optional<LossModel> parse_loss_model(const std::string& name) {
  for (LossModel m : {LossModel::none, LossModel::bernoulli, LossModel::gilbert_elliott})
    if (name == to_string(m)) return m;
  return std::nullopt;
}

std::optional<BudgetPolicy> parse_budget_policy(const std::string& name) {
  for (BudgetPolicy p : {BudgetPolicy::drop, BudgetPolicy::lower_ratio})
    if (name == to_string(p)) return p;
  return std::nullopt;
}

ConnectivityConfig load_connectivity(YamlReader& r) {
  ConnectivityConfig c;
  r.get("range_m", c.range_m, 0.0, kMaxRangeM);
  r.get("max_partners", c.max_partners, 0u, kMaxPartners);
  load_loss(r.child("loss"), c.loss);
  r.get("latency_steps", c.latency_steps, 0u, kMaxLatencySteps);
  r.get("budget_bytes_per_step", c.budget_bytes_per_step, uint64_t(0), uint64_t(1) << 40);
  std::string policy = to_string(BudgetPolicy::drop);
  r.get("budget_policy", policy);
  if (const auto p = parse_budget_policy(policy)) {
    c.budget_policy = *p;
  } else {
    r.fail("budget_policy",
           "unknown policy '" + policy + "' (" + choices(budget_policy_names()) + ")");
  }
  if (r.has("outages")) {
    r.mark_seen("outages");
    const YAML::Node list = r.node()["outages"];
    if (!list.IsSequence()) r.fail("outages", "expected a list");
    for (size_t i = 0; i < list.size(); ++i) {
      if (!list[i].IsMap()) r.fail("outages", "entry " + std::to_string(i) + " is not a mapping");
      c.outages.push_back(load_outage(
          YamlReader(list[i], r.file(), r.key_path("outages[" + std::to_string(i) + "]"))));
    }
  }
  r.finish();
  return c;
}

void check_connectivity(const ConnectivityConfig& c, const std::string& where) {
  auto in01 = [](double v) { return v >= 0.0 && v <= 1.0; };
  if (!(c.range_m >= 0.0 && c.range_m <= kMaxRangeM)) {
    throw Error(where + ": range_m", "must be in [0, 10000]");
  }
  if (c.max_partners > kMaxPartners) throw Error(where + ": max_partners", "must be <= 1000");
  if (c.latency_steps > kMaxLatencySteps) {
    throw Error(where + ": latency_steps", "must be <= 1000");
  }
  const LossConfig& l = c.loss;
  if (!in01(l.p) || !in01(l.p_good_to_bad) || !in01(l.p_bad_to_good) || !in01(l.loss_good) ||
      !in01(l.loss_bad)) {
    throw Error(where + ": loss", "probabilities must be in [0, 1]");
  }
}

void apply_overrides(ConnectivityConfig& c, const ConnectivityOverrides& o,
                     const std::string& where) {
  if (o.range_m) c.range_m = *o.range_m;
  if (o.loss_p) {
    c.loss.model = LossModel::bernoulli;
    c.loss.p = *o.loss_p;
  }
  if (o.latency_steps) c.latency_steps = *o.latency_steps;
  if (o.budget_bytes_per_step) c.budget_bytes_per_step = *o.budget_bytes_per_step;
  check_connectivity(c, where);
}

}  // namespace coopsim::comm
