// Matrix -> cells: one run cell per scenario x method x connectivity profile x CAV
// count x seed of each run group, one cell per component; each with the JSON of
// everything its result depends on and that JSON's hash (timeouts are not part of it:
// a longer timeout measures the same thing).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

#include "coopsim/common/atomic_file.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/stable_hash.hpp"
#include "coopsim/jobs/bench.hpp"

namespace fs = std::filesystem;

namespace coopsim::jobs {

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

namespace {

std::string scenario_name(const std::string& manifest) {
  return fs::path(manifest).parent_path().filename().string();
}

nlohmann::json profile_json(const BenchConnectivity& c) {
  nlohmann::json j{{"name", c.name}};
  if (c.range_m >= 0) j["range_m"] = c.range_m;
  if (c.loss >= 0) j["loss"] = c.loss;
  if (c.latency_steps >= 0) j["latency_steps"] = c.latency_steps;
  if (c.budget_bytes_per_step >= 0) j["budget_bytes_per_step"] = c.budget_bytes_per_step;
  if (!c.budget_policy.empty()) j["budget_policy"] = c.budget_policy;
  if (!c.outages.empty()) {
    nlohmann::json list = nlohmann::json::array();
    for (const BenchOutage& o : c.outages) {
      nlohmann::json e{{"begin_step", o.begin_step}, {"end_step", o.end_step}};
      if (!o.cav.empty()) e["cav"] = o.cav;
      if (!o.area.empty()) e["area"] = o.area;
      list.push_back(e);
    }
    j["outages"] = list;
  }
  return j;
}

std::string hash_of(const nlohmann::json& j) {
  return hex64(fnv1a(j.dump()));
}

}  // namespace

std::vector<BenchCell> expand_cells(const BenchMatrix& m) {
  std::vector<BenchCell> cells;
  for (const BenchRunGroup& g : m.runs) {
    for (const std::string& scenario : g.scenarios) {
      const std::string manifest_hash = hex64(fnv1a(read_text_file(scenario)));
      for (const std::string& method : g.methods)
        for (const BenchConnectivity& conn : g.connectivity)
          for (int cavs : g.cavs)
            for (std::uint64_t seed : g.seeds) {
              BenchCell c;
              c.kind = "run";
              c.scenario = scenario;
              c.method = method;
              c.connectivity = conn;
              c.cavs = cavs;
              c.seed = seed;
              c.steps = g.steps;
              c.repetitions = g.repetitions;
              c.threads = g.threads;
              c.timing_checks = g.timing_checks;
              c.memory = g.memory;
              c.key = "run/" + scenario_name(scenario) + "/" + method + "/" + conn.name + "/cavs" +
                      (cavs > 0 ? std::to_string(cavs) : std::string("_manifest")) + "/seed" +
                      std::to_string(seed) + "/steps" + std::to_string(g.steps);
              c.config = {{"kind", "run"},
                          {"scenario", scenario_name(scenario)},
                          {"manifest_hash", manifest_hash},
                          {"method", method},
                          {"connectivity", profile_json(conn)},
                          {"cavs", cavs},
                          {"seed", seed},
                          {"steps", g.steps},
                          {"repetitions", g.repetitions},
                          {"threads", g.threads},
                          {"timing_checks", g.timing_checks}};
              if (g.memory.enabled())  // absent otherwise: older cells keep their hashes
                c.config["memory"] = {{"sample_s", g.memory.sample_s},
                                      {"warmup_frac", g.memory.warmup_frac},
                                      {"max_growth", g.memory.max_growth}};
              c.config_hash = hash_of(c.config);
              cells.push_back(std::move(c));
            }
    }
  }
  for (const BenchComponent& comp : m.components) {
    BenchCell c;
    c.kind = "component";
    c.component = comp;
    c.repetitions = m.repetitions;
    c.key = "component/" + comp.name;
    c.config = {{"kind", "component"},
                {"component", comp.name},
                {"numbers", comp.numbers},
                {"repetitions", m.repetitions}};
    if (!comp.scenario.empty()) {
      c.config["scenario"] = scenario_name(comp.scenario);
      c.config["manifest_hash"] = hex64(fnv1a(read_text_file(comp.scenario)));
    }
    c.config_hash = hash_of(c.config);
    cells.push_back(std::move(c));
  }
  std::sort(cells.begin(), cells.end(),
            [](const BenchCell& a, const BenchCell& b) { return a.key < b.key; });
  for (std::size_t i = 1; i < cells.size(); ++i)
    if (cells[i].key == cells[i - 1].key)
      throw Error(m.file + ": runs", "two run groups give the same cell " + cells[i].key);
  return cells;
}

std::string matrix_hash(const BenchMatrix& m, const std::vector<BenchCell>& cells) {
  std::uint64_t h = fnv1a(m.name);
  for (const BenchCell& c : cells) {
    h = fnv1a(h, c.key.data(), c.key.size());
    h = fnv1a(h, c.config_hash.data(), c.config_hash.size());
  }
  return hex64(h);
}

}  // namespace coopsim::jobs
