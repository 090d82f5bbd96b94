#include "coopsim/sim_bridge/scenario_manifest.hpp"

#include <filesystem>

#include "coopsim/common/error.hpp"
#include "coopsim/common/file_size_cap.hpp"
#include "coopsim/common/yaml_config.hpp"
#include "coopsim/sim_bridge/net_version.hpp"

namespace fs = std::filesystem;

namespace coopsim::sim_bridge {

std::string ScenarioManifest::split_of(int step) const {
  if (train.contains(step)) return "train";
  if (val.contains(step)) return "val";
  if (test.contains(step)) return "test";
  return "";
}

namespace {

StepRange read_range(YamlReader& r, const std::string& key, StepRange def) {
  if (!r.has(key)) return def;
  r.mark_seen(key);
  const YAML::Node n = r.node()[key];
  if (!n.IsSequence() || n.size() != 2) r.fail(key, "expected [begin, end] in steps");
  // yaml-cpp's own conversion error names neither the file nor the key (found by the
  // scenario_manifest fuzzer: `train: [0, x]` reached the user as "bad conversion").
  StepRange out;
  try {
    out = {n[0].as<int>(), n[1].as<int>()};
  } catch (const YAML::Exception&) {
    r.fail(key, "expected [begin, end] as whole numbers of steps");
  }
  if (out.begin < 0 || out.end < out.begin) r.fail(key, "need 0 <= begin <= end");
  return out;
}

CavSelection read_cavs(YamlReader r) {
  CavSelection c;
  std::string mode = "count";
  r.get("mode", mode);
  if (mode == "count") {
    c.mode = CavMode::kCount;
  } else if (mode == "ids") {
    c.mode = CavMode::kIds;
  } else if (mode == "rate") {
    c.mode = CavMode::kRate;
  } else if (mode == "nearest") {
    c.mode = CavMode::kNearest;
  } else {
    r.fail("mode", "expected count, ids, rate or nearest, got '" + mode + "'");
  }
  r.get("count", c.count, 0, 4096);
  r.get("ids", c.ids);
  r.get("rate", c.rate, 0.0, 1.0);
  r.get("seed", c.seed);
  r.get("anchor", c.anchor);
  r.get("at_step", c.at_step, 1, 100000000);
  if (c.mode == CavMode::kNearest && c.count < 1) r.fail("count", "mode nearest needs count >= 1");
  if (c.mode == CavMode::kIds && c.ids.empty()) r.fail("ids", "mode ids needs a list of ids");
  r.finish();
  return c;
}

}  // namespace

ScenarioManifest load_scenario(const std::string& path) {
  if (!path_exists(path)) throw Error(path, "scenario not found");
  ScenarioManifest m;
  const auto ext = fs::path(path).extension().string();
  if (ext == ".sumocfg" || ext == ".xml") {
    m.name = fs::path(path).stem().string();
    m.sumocfg_path = path;
    check_sumocfg_net_version(path);
    return m;
  }
  if (ext != ".yaml" && ext != ".yml") {
    throw Error(path, "expected a scenario manifest (.yaml) or a SUMO config (.sumocfg)");
  }
  YamlReader r = YamlReader::load_file(path);
  m.manifest_path = path;
  m.name = fs::path(path).parent_path().filename().string();
  r.get("name", m.name);
  std::string cfg;
  r.require("sumocfg", cfg);
  m.sumocfg_path = (fs::path(path).parent_path() / cfg).lexically_normal().string();
  if (!path_exists(m.sumocfg_path)) r.fail("sumocfg", "file not found: " + m.sumocfg_path);
  // Every command loads its scenario first: a network from a newer SUMO fails here, in
  // one line, before SUMO starts or the world is parsed.
  check_sumocfg_net_version(m.sumocfg_path);
  r.get("step_length_s", m.step_length_s, 0.001, 10.0);
  r.get("duration_steps", m.duration_steps, 1, 10000000);
  r.get("seed", m.seed);
  m.cavs = read_cavs(r.child("cavs"));
  for (const char* key : {"lidar", "connectivity"}) {
    if (!r.has(key)) continue;
    r.mark_seen(key);
    const YAML::Node n = r.node()[key];
    if (!n.IsMap()) r.fail(key, "expected a mapping");
    (std::string(key) == "lidar" ? m.lidar : m.connectivity) = n;
  }
  if (r.has("splits")) {
    YamlReader s = r.child("splits");
    m.train = read_range(s, "train", m.train);
    m.val = read_range(s, "val", m.val);
    m.test = read_range(s, "test", m.test);
    s.finish();
  } else {
    // Default split: 70 / 15 / 15 % of the duration.
    const int d = m.duration_steps;
    m.train = {0, d * 70 / 100};
    m.val = {d * 70 / 100, d * 85 / 100};
    m.test = {d * 85 / 100, d};
  }
  r.finish();
  return m;
}

}  // namespace coopsim::sim_bridge
