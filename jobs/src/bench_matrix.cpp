// The matrix file of `coopsim bench`: a typed config that rejects a bad value naming
// the file and the dotted key (YamlReader), and every unknown key (a typo).
//
//   name: nightly
//   scenario_root: ../scenarios   # scenario names -> <root>/<name>/scenario.yaml
//   timeout_s: 600                # per child process
//   tolerance: 0.10               # timing rule (bench_regression.cpp)
//   repetitions: 3                # component repetitions
//   retries: 0                    # a failed child run again (per cell; stored as `retries`)
//   runs:                         # a mapping, or a list of them (groups)
//     scenarios: [urban_grid]
//     methods: [core, late]
//     cavs: [3]                   # --cavs N: the first N departing; 0: the manifest's
//     seeds: [42]
//     steps: 60
//     repetitions: 1
//     threads: 2
//     timing_checks: [cpu_ms_per_step]   # default with repetitions >= 2, else none
//     memory: {sample_s: 5, warmup_frac: 0.1, max_growth: 0.10}   # a soak (RSS sampled)
//     connectivity:               # name -> profile ({} = the manifest's)
//       ideal: {}
//       lossy: {loss: 0.3, latency_steps: 2}
//       budget: {budget_bytes_per_step: 30000, budget_policy: lower_ratio}
//       outage: {outages: [{cav: "*", begin_step: 10, end_step: 20}]}
//   components:
//     core_model: {frames: 5, partners: 2}
//     raycast: {}
//     comm_latency: {seconds: 1}
//     bridge: {scenario: urban_grid, steps: 300}
#include <filesystem>
#include <set>

#include "bench_internal.hpp"
#include "coopsim/common/method_names.hpp"
#include "coopsim/common/yaml_config.hpp"
#include "coopsim/jobs/bench.hpp"

namespace fs = std::filesystem;

namespace coopsim::jobs {

namespace {

const std::map<std::string, std::set<std::string>> kComponentKeys{
    {"core_model", {"frames", "partners"}},
    {"raycast", {}},
    {"comm_latency", {"seconds", "bytes"}},
    {"bridge", {"steps"}},
};

std::string plain_name(YamlReader& r, const std::string& key, const std::string& value) {
  if (value.empty() ||
      value.find_first_not_of("abcdefghijklmnopqrstuvwxyz"
                              "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") != std::string::npos)
    r.fail(key, "'" + value + "' is not a plain name (letters, digits, _ - .)");
  return value;
}

std::string resolve_scenario(YamlReader& r, const std::string& key, const std::string& entry,
                             const fs::path& matrix_dir, const fs::path& root) {
  fs::path p;
  if (entry.size() > 5 && entry.substr(entry.size() - 5) == ".yaml")
    p = fs::path(entry).is_absolute() ? fs::path(entry) : matrix_dir / entry;
  else
    p = root / plain_name(r, key, entry) / "scenario.yaml";
  p = p.lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) r.fail(key, "scenario '" + entry + "': no " + p.string());
  return p.string();
}

template <class T>
std::vector<T> nonempty_list(YamlReader& r, const std::string& key) {
  std::vector<T> v;
  r.require(key, v);
  if (v.empty()) r.fail(key, "the list is empty");
  return v;
}

BenchOutage read_outage(YamlReader r) {
  BenchOutage o;
  r.get("cav", o.cav);
  r.get("area", o.area);
  if (o.cav.empty() == o.area.empty())
    r.fail("cav", "an outage names a cav (\"*\": all) or an area");
  if (!o.area.empty() && o.area.size() != 4) r.fail("area", "expected [xmin, ymin, xmax, ymax]");
  r.require("begin_step", o.begin_step);
  r.require("end_step", o.end_step);
  if (o.begin_step < 0 || o.end_step <= o.begin_step)
    r.fail("end_step", "expected 0 <= begin_step < end_step");
  r.finish();
  return o;
}

BenchConnectivity read_profile(YamlReader r, const std::string& name) {
  BenchConnectivity c;
  c.name = name;
  if (r.has("range_m")) r.get("range_m", c.range_m, 1.0, 10000.0);
  if (r.has("loss")) r.get("loss", c.loss, 0.0, 1.0);
  if (r.has("latency_steps")) r.get("latency_steps", c.latency_steps, 0, 1000);
  if (r.has("budget_bytes_per_step"))
    r.get("budget_bytes_per_step", c.budget_bytes_per_step, std::int64_t{0}, std::int64_t{1} << 40);
  r.get("budget_policy", c.budget_policy);
  if (!c.budget_policy.empty() && c.budget_policy != "drop" && c.budget_policy != "lower_ratio")
    r.fail("budget_policy", "'" + c.budget_policy + "' is not drop | lower_ratio");
  if (r.has("outages")) {
    r.mark_seen("outages");
    const YAML::Node list = r.node()["outages"];
    if (!list.IsSequence()) r.fail("outages", "expected a list");
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].IsMap()) r.fail("outages", "entry " + std::to_string(i) + " is not a mapping");
      c.outages.push_back(
          read_outage(YamlReader(list[i], r.file(), r.key_path("outages." + std::to_string(i)))));
    }
  }
  r.finish();
  return c;
}

BenchRunGroup read_runs(YamlReader r, const fs::path& dir, const fs::path& root) {
  BenchRunGroup g;
  for (const auto& s : nonempty_list<std::string>(r, "scenarios"))
    g.scenarios.push_back(resolve_scenario(r, "scenarios", s, dir, root));
  g.methods = nonempty_list<std::string>(r, "methods");
  for (const auto& m : g.methods)
    if (model_method_index(m) < 0)
      r.fail("methods", "unknown method '" + m + "' (" + method_name_list(false) + ")");
  g.cavs = nonempty_list<int>(r, "cavs");
  for (int n : g.cavs)
    if (n < 0 || n > 256)
      r.fail("cavs", "value " + std::to_string(n) + " outside [0, 256] (0: the manifest's CAVs)");
  g.seeds = nonempty_list<std::uint64_t>(r, "seeds");
  r.get("steps", g.steps, 1, 100000);
  r.get("repetitions", g.repetitions, 1, 100);
  r.get("threads", g.threads, 1, 256);
  if (g.repetitions >= 2) g.timing_checks = {"cpu_ms_per_step"};
  r.get("timing_checks", g.timing_checks);
  for (const auto& t : g.timing_checks)
    if (bench::metric_info(t).kind != bench::MetricKind::timing)
      r.fail("timing_checks", "'" + t +
                                  "' is not a timing metric (cpu_ms_per_step, "
                                  "real_time_factor, mean_step_ms, mean_raycast_all_ms, "
                                  "agent_<stage>_ms, wall_s, cpu_s)");
  if (r.has("memory")) {
    YamlReader mem = r.child("memory");
    if (!mem.has("sample_s")) mem.fail("sample_s", "required (seconds between samples)");
    mem.get("sample_s", g.memory.sample_s, 0.05, 3600.0);
    mem.get("warmup_frac", g.memory.warmup_frac, 0.0, 0.9);
    mem.get("max_growth", g.memory.max_growth, 0.0, 10.0);
    mem.finish();
  }
  if (!r.has("connectivity")) {
    BenchConnectivity manifest;
    manifest.name = "manifest";
    g.connectivity.push_back(manifest);
  } else {
    YamlReader c = r.child("connectivity");
    for (const auto& kv : c.node()) {
      const std::string name = plain_name(c, "<key>", kv.first.as<std::string>());
      if (!kv.second.IsMap() && !kv.second.IsNull())
        c.fail(name, "expected a mapping ({} = manifest)");
      c.mark_seen(name);
      g.connectivity.push_back(
          read_profile(YamlReader(kv.second.IsNull() ? YAML::Node(YAML::NodeType::Map) : kv.second,
                                  c.file(), c.key_path(name)),
                       name));
    }
    if (g.connectivity.empty()) r.fail("connectivity", "no profile");
  }
  r.finish();
  return g;
}

BenchComponent read_component(YamlReader r, const std::string& name, const fs::path& dir,
                              const fs::path& root) {
  BenchComponent c;
  c.name = name;
  for (const std::string& k : kComponentKeys.at(name)) {
    if (!r.has(k)) continue;
    double v = 0;
    r.get(k, v, 0.0, 1e9);
    c.numbers[k] = v;
  }
  if (name == "bridge") {
    std::string s = "urban_grid";
    r.get("scenario", s);
    c.scenario = resolve_scenario(r, "scenario", s, dir, root);
  }
  r.finish();
  return c;
}

}  // namespace

BenchMatrix load_bench_matrix(const std::string& path) {
  YamlReader r = YamlReader::load_file(path);
  BenchMatrix m;
  m.file = path;
  const fs::path dir = fs::absolute(path).parent_path();
  r.require("name", m.name);
  plain_name(r, "name", m.name);
  std::string root = "../scenarios";
  r.get("scenario_root", root);
  const fs::path root_dir = fs::path(root).is_absolute() ? fs::path(root) : dir / root;
  r.get("timeout_s", m.timeout_s, 0.1, 86400.0);
  r.get("tolerance", m.tolerance, 0.0, 100.0);
  r.get("repetitions", m.repetitions, 1, 100);
  r.get("retries", m.retries, 0, 5);
  r.get("bin_dir", m.bin_dir);
  if (r.has("runs")) {
    r.mark_seen("runs");
    const YAML::Node runs = r.node()["runs"];
    if (runs.IsMap()) {
      m.runs.push_back(read_runs(YamlReader(runs, path, "runs"), dir, root_dir));
    } else if (runs.IsSequence()) {
      for (std::size_t i = 0; i < runs.size(); ++i) {
        if (!runs[i].IsMap()) r.fail("runs." + std::to_string(i), "expected a mapping");
        m.runs.push_back(
            read_runs(YamlReader(runs[i], path, "runs." + std::to_string(i)), dir, root_dir));
      }
    } else {
      r.fail("runs", "expected a mapping or a list of mappings");
    }
  }
  if (r.has("components")) {
    YamlReader c = r.child("components");
    for (const auto& kv : c.node()) {
      const std::string name = kv.first.as<std::string>();
      c.mark_seen(name);
      if (!kComponentKeys.count(name))
        c.fail(name, "unknown component (core_model, raycast, comm_latency, bridge)");
      const YAML::Node body = kv.second.IsNull() ? YAML::Node(YAML::NodeType::Map) : kv.second;
      if (!body.IsMap()) c.fail(name, "expected a mapping");
      m.components.push_back(
          read_component(YamlReader(body, path, c.key_path(name)), name, dir, root_dir));
    }
  }
  if (m.runs.empty() && m.components.empty())
    r.fail("runs", "the matrix has no runs and no components");
  r.finish();
  return m;
}

}  // namespace coopsim::jobs
