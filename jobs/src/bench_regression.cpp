// A night against its baseline, cell by cell (same cell key and config hash).
//   quality (AP, IoU, bytes, partners, collisions, hard brakes): exact. A coopsim run
//     repeats bit for bit for a seed (checked: the repetitions of a cell must agree, and
//     the bench tests compare sharded and unsharded nights, run concurrently, exactly),
//     so any change is a behaviour change: in the worse direction a regression, in the
//     better one "improved". A metric whose repetitions disagreed (stored with _reps) is
//     compared with the baseline's [min, max] interval instead, and the rule says so.
//   timing (the cell's timing_checks, each component's ratio): the median of the
//     cell's repetitions is a regression when it is beyond the baseline's repetitions'
//     [min, max] by more than `tolerance` x the baseline median in the worse direction.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "bench_internal.hpp"

namespace coopsim::jobs::bench {

namespace {

std::vector<double> values_of(const nlohmann::json& m, const std::string& name) {
  if (m.contains(name + "_reps") && m[name + "_reps"].is_array())
    return m[name + "_reps"].get<std::vector<double>>();
  if (m.contains(name) && m[name].is_number()) return {m[name].get<double>()};
  return {};
}

std::string fmt(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

Check compare_metric(const CellRow& cur, const CellRow& base, const std::string& name, bool timing,
                     double tol) {
  Check c;
  c.cell_key = cur.cell_key;
  c.metric = name;
  const MetricInfo info = metric_info(name);
  const std::vector<double> now = values_of(cur.metrics, name), was = values_of(base.metrics, name);
  c.has_value = !now.empty();
  c.has_baseline = !was.empty();
  if (c.has_value) c.value = median(now);
  if (c.has_baseline) c.baseline = median(was);
  const bool reps = cur.metrics.contains(name + "_reps") || base.metrics.contains(name + "_reps");
  const double lo = was.empty() ? 0 : *std::min_element(was.begin(), was.end());
  const double hi = was.empty() ? 0 : *std::max_element(was.begin(), was.end());
  if (timing) {
    c.rule = "median of " + std::to_string(std::max<std::size_t>(1, now.size())) +
             " vs baseline [min, max] of " + std::to_string(was.size()) + " +- " + fmt(100 * tol) +
             "% of its median, " + (info.higher_better ? "higher" : "lower") + " is better";
  } else {
    c.rule = reps ? "interval: repetitions disagreed (not deterministic), baseline [min, max]"
                  : "exact (deterministic for a seed)";
  }
  if (!c.has_value && !c.has_baseline) {
    c.verdict = "ok";
    c.message = "undefined in both nights";
    return c;
  }
  if (!c.has_baseline) {
    c.verdict = "new";
    c.message = "no baseline value";
    return c;
  }
  if (!c.has_value) {
    c.verdict = "regression";
    c.message = name + " missing (baseline " + fmt(c.baseline) + ")";
    return c;
  }
  const double slack = timing ? tol * std::abs(c.baseline) : 0.0;
  const bool exact = !timing && !reps;
  const bool above = exact ? c.value > c.baseline : c.value > hi + slack;
  const bool below = exact ? c.value < c.baseline : c.value < lo - slack;
  const bool worse = info.higher_better ? below : above;
  const bool better = info.higher_better ? above : below;
  c.verdict = worse ? "regression" : better ? "improved" : "ok";
  c.message = name + " " + fmt(c.value) + " vs baseline " + fmt(c.baseline);
  if (c.baseline != 0) c.message += " (ratio " + fmt(c.value / c.baseline) + ")";
  if (!exact) c.message += ", baseline range [" + fmt(lo) + ", " + fmt(hi) + "]";
  if (worse) c.message += ": worse than the rule allows (" + c.rule + ")";
  return c;
}

// A soak's memory: absolute, like "completed" (a leak is a leak whatever the baseline).
Check memory_check(const CellRow& c, const nlohmann::json& config) {
  const double warmup = config["memory"].value("warmup_frac", 0.1);
  const double limit = config["memory"].value("max_growth", 0.1);
  Check k;
  k.cell_key = c.cell_key;
  k.metric = "rss_growth";
  k.rule = "peak RSS after the first " + fmt(100 * warmup) +
           "% of the wall time <= " + fmt(100 * limit) + "% above the highest RSS of that part";
  const std::vector<double> v = values_of(c.metrics, "rss_growth");
  if (v.empty()) {
    k.verdict = "failed";
    k.message = "no memory samples (the run was too short for its sample_s?)";
    return k;
  }
  k.has_value = true;
  k.value = *std::max_element(v.begin(), v.end());  // the worst repetition
  k.has_baseline = true;
  k.baseline = limit;
  k.verdict = k.value > limit ? "regression" : "ok";
  char text[200];
  std::snprintf(text, sizeof text,
                "warm-up RSS up to %.1f MB, peak after it %.1f MB: growth %.2f%% (limit %.0f%%)",
                c.metrics.value("rss_warm_mb", 0.0), c.metrics.value("rss_peak_mb", 0.0),
                100 * k.value, 100 * limit);
  k.message = text;
  return k;
}

}  // namespace

std::vector<Check> compare_cells(const std::vector<CellRow>& cells,
                                 const std::vector<CellRow>& baseline, double tolerance) {
  std::map<std::string, const CellRow*> base;
  for (const CellRow& b : baseline) base[b.cell_key] = &b;
  std::vector<Check> out;
  for (const CellRow& c : cells) {
    Check run;
    run.cell_key = c.cell_key;
    run.metric = "completed";
    run.rule = "the cell's processes exit 0 and report their metrics";
    run.verdict = c.status == "done" ? "ok" : "failed";
    run.message = c.status == "done" ? "" : (c.error.empty() ? "status " + c.status : c.error);
    out.push_back(run);
    if (c.status != "done") continue;
    const auto config = nlohmann::json::parse(c.config_json, nullptr, false);
    if (config.is_object() && config.contains("memory")) out.push_back(memory_check(c, config));
    std::vector<std::pair<std::string, bool>> metrics;  // name, timing
    for (const auto& [name, v] : c.metrics.items())
      if (metric_info(name).kind == MetricKind::quality) metrics.emplace_back(name, false);
    for (const std::string& t : checked_timings(config)) metrics.emplace_back(t, true);
    const auto it = base.find(c.cell_key);
    if (it != base.end())
      for (const auto& [name, v] : it->second->metrics.items())
        if (metric_info(name).kind == MetricKind::quality && !c.metrics.contains(name))
          metrics.emplace_back(name, false);
    for (const auto& [name, timing] : metrics) {
      Check k;
      if (it == base.end() || it->second->status != "done") {
        k.cell_key = c.cell_key;
        k.metric = name;
        k.has_value = c.metrics.contains(name);
        if (k.has_value) k.value = median(values_of(c.metrics, name));
        k.verdict = "new";
        k.message = it == base.end() ? "cell not in the baseline night" : "baseline cell failed";
      } else if (it->second->config_hash != c.config_hash) {
        k.cell_key = c.cell_key;
        k.metric = name;
        k.verdict = "new";
        k.message = "config changed (hash " + it->second->config_hash + " -> " + c.config_hash +
                    "): not compared";
      } else {
        k = compare_metric(c, *it->second, name, timing, tolerance);
      }
      out.push_back(k);
    }
  }
  return out;
}

}  // namespace coopsim::jobs::bench
