// The metric table of `coopsim bench`: which stored numbers are quality (compared
// exactly: a run repeats bit for bit for a seed), which are timings (compared as
// ratios by the spread rule) and which only inform; a run's summary.json flattened;
// repetitions combined; the test-only injection.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>

#include "bench_internal.hpp"
#include "coopsim/common/error.hpp"

namespace coopsim::jobs::bench {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

const std::map<std::string, std::vector<std::string>> kComponentChecks{
    {"core_model", {"model_cpu_ms_per_agent"}},
    {"raycast", {"lidar_full_over_bare"}},
    {"comm_latency", {"comm_over_ddsperf_median"}},
    {"bridge", {"bridge_libsumo_cpu_x_sumo"}},
};

}  // namespace

MetricInfo metric_info(const std::string& n) {
  using K = MetricKind;
  static const std::map<std::string, MetricInfo> quality{
      {"ap50", {K::quality, true}},
      {"ap70", {K::quality, true}},
      {"seg_iou_vehicle", {K::quality, true}},
      {"seg_iou_road", {K::quality, true}},
      {"seg_iou_lane", {K::quality, true}},
      {"bytes_per_message_mean", {K::quality, false}},
      {"links_delivered_fraction", {K::quality, true}},
      {"partners_used_mean", {K::quality, true}},
      {"collisions", {K::quality, false}},
      {"hard_brakes", {K::quality, false}},
      {"frames_scored", {K::quality, true}},
  };
  if (const auto it = quality.find(n); it != quality.end()) return it->second;
  if (n == "real_time_factor" || ends_with(n, "_over_bare") || ends_with(n, "_x_sumo") ||
      ends_with(n, "_mrays_per_s"))
    return {K::timing, true};
  if (ends_with(n, "_ms") || ends_with(n, "_us") || ends_with(n, "_s") ||
      ends_with(n, "_ms_per_agent") || ends_with(n, "_ms_per_step") ||
      n.find("_over_ddsperf") != std::string::npos)
    return {K::timing, false};
  return {K::info, true};
}

std::vector<std::string> checked_timings(const nlohmann::json& config) {
  if (config.value("kind", "") == "run")
    return config.value("timing_checks", std::vector<std::string>{});
  const auto it = kComponentChecks.find(config.value("component", ""));
  return it == kComponentChecks.end() ? std::vector<std::string>{} : it->second;
}

nlohmann::json run_metrics(const nlohmann::json& s) {
  nlohmann::json m = nlohmann::json::object();
  const auto put = [&m](const std::string& name, const nlohmann::json& v) {
    if (v.is_number() && std::isfinite(v.get<double>())) m[name] = v;
  };
  for (const char* ap : {"ap50", "ap70"})
    if (s.contains(ap) && s[ap].value("defined", false)) put(ap, s[ap]["value"]);
  if (s.contains("seg_iou"))
    for (const char* c : {"vehicle", "road", "lane"})
      if (s["seg_iou"].contains(c) && s["seg_iou"][c].value("defined", false))
        put(std::string("seg_iou_") + c, s["seg_iou"][c]["iou"]);
  if (s.contains("messages"))
    for (const char* k :
         {"bytes_per_message_mean", "links_delivered_fraction", "partners_used_mean"})
      if (s["messages"].contains(k)) put(k, s["messages"][k]);
  if (s.contains("safety"))
    for (const char* k : {"collisions", "hard_brakes"})
      if (s["safety"].contains(k)) put(k, s["safety"][k]);
  for (const char* k :
       {"frames_scored", "real_time_factor", "mean_step_ms", "mean_raycast_all_ms", "wall_s"})
    if (s.contains(k)) put(k, s[k]);
  if (s.contains("mean_agent_stage_ms") && s["mean_agent_stage_ms"].is_object())
    for (const auto& [k, v] : s["mean_agent_stage_ms"].items()) put("agent_" + k, v);
  return m;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

nlohmann::json combine_reps(const std::vector<nlohmann::json>& reps) {
  nlohmann::json out = nlohmann::json::object();
  if (reps.empty()) return out;
  for (const auto& [name, first] : reps.front().items()) {
    std::vector<double> values;
    for (const auto& r : reps)
      if (r.contains(name) && r[name].is_number()) values.push_back(r[name].get<double>());
    if (values.size() != reps.size()) continue;  // not measured in every repetition
    const bool same =
        std::all_of(values.begin(), values.end(), [&](double x) { return x == values.front(); });
    const bool timing = metric_info(name).kind == MetricKind::timing;
    out[name] = same ? first : nlohmann::json(median(values));
    if ((timing || !same) && reps.size() > 1) out[name + "_reps"] = values;
  }
  return out;
}

std::string injection_text() {
  const char* v = std::getenv("COOPSIM_BENCH_INJECT");
  return v ? v : "";
}

void apply_injection(const std::string& injection, nlohmann::json& metrics) {
  if (injection.empty()) return;
  if (const auto comma = injection.find(','); comma != std::string::npos) {
    apply_injection(injection.substr(0, comma), metrics);  // "slowdown:0.2,ap_drop:0.2"
    apply_injection(injection.substr(comma + 1), metrics);
    return;
  }
  const auto colon = injection.find(':');
  const std::string what = injection.substr(0, colon);
  double f = 0;
  try {
    f = colon == std::string::npos ? -1 : std::stod(injection.substr(colon + 1));
  } catch (const std::exception&) {
    f = -1;
  }
  if ((what != "slowdown" && what != "ap_drop") || !(f > 0 && f < 100))
    throw UsageError("COOPSIM_BENCH_INJECT",
                     "'" + injection + "': expected slowdown:F or ap_drop:F (test injection)");
  for (auto& [name, v] : metrics.items()) {
    const bool reps = ends_with(name, "_reps");
    const std::string base = reps ? name.substr(0, name.size() - 5) : name;
    double scale = 1.0;
    if (what == "ap_drop" && (base == "ap50" || base == "ap70")) scale = 1.0 - std::min(f, 1.0);
    if (what == "slowdown") {
      const MetricInfo i = metric_info(base);
      if (i.kind == MetricKind::timing) scale = i.higher_better ? 1.0 / (1.0 + f) : 1.0 + f;
    }
    if (scale == 1.0) continue;
    if (reps)
      for (auto& x : v) x = x.get<double>() * scale;
    else if (v.is_number())
      v = v.get<double>() * scale;
  }
}

}  // namespace coopsim::jobs::bench
