// The component benchmarks of a matrix: the existing bench programs run as they are,
// their printed tables read back into flat metrics (ratios first: a ratio of two
// measurements taken together moves less with the machine's load than either).
//   core_model    bench_core_model FRAMES PARTNERS core: ms per agent per frame
//   raycast       bench_raycast --quick: full lidar pipeline / bare Embree rtcIntersect16
//   comm_latency  bench_comm_latency: feature message one-way latency / ddsperf's
//   bridge        bench/sim_bridge/bridge_bench.sh: coopsim bridge / sumo alone
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "bench_internal.hpp"

namespace fs = std::filesystem;

namespace coopsim::jobs::bench {

namespace {

bool executable(const std::string& p) {
  return ::access(p.c_str(), X_OK) == 0;
}

std::string number(const BenchComponent& c, const std::string& key, double fallback) {
  const auto it = c.numbers.find(key);
  const double v = it == c.numbers.end() ? fallback : it->second;
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string program(const std::string& bin_dir, const std::string& name, std::string& why) {
  const std::string p = (fs::path(bin_dir) / name).string();
  if (!executable(p) && why.empty())
    why =
        "component program " + p + " not found (cmake --build build/release --target " + name + ")";
  return p;
}

double to_d(const std::string& s) {
  return std::stod(s);
}

void core_model(const std::string& out, nlohmann::json& m) {
  static const std::regex row(
      R"(^(bev \(130k points\)|encode|compress|decompress\+warp|fuse|heads|nms|total \(wall\)|total \(process cpu\))\s+([0-9.]+)\s+([0-9.]+))");
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::smatch g;
    if (!std::regex_search(line, g, row)) continue;
    std::string stage = g[1];
    if (stage == "total (wall)")
      stage = "wall";
    else if (stage == "total (process cpu)")
      stage = "cpu";
    else if (stage == "decompress+warp")
      stage = "decompress_warp";
    else if (stage.rfind("bev", 0) == 0)
      stage = "bev";
    m["model_" + stage + "_ms_per_agent"] = to_d(g[2]);
    m["model_" + stage + "_ms_per_agent_2threads"] = to_d(g[3]);
  }
  static const std::regex bytes(R"(message bytes ([0-9]+))");
  std::smatch g;
  if (std::regex_search(out, g, bytes)) m["model_message_bytes"] = to_d(g[1]);
}

void raycast(const std::string& out, nlohmann::json& m) {
  // "  avx2   26.19   5.01 |   23.55   5.57  117556 |   0.899   0.672"
  static const std::regex row(
      R"(^\s+(portable|avx2|avx512)\s+([0-9.]+)\s+([0-9.]+)\s+\|\s+([0-9.]+)\s+([0-9.]+)\s+([0-9]+)\s+\|\s+([0-9.]+))");
  std::istringstream in(out);
  std::string best;
  for (std::string line; std::getline(in, line);) {
    std::smatch g;
    if (!std::regex_search(line, g, row)) continue;
    best = g[1];  // listed from portable up: the last is the path runs use
    const std::string p = "raycast_" + best;
    m[p + "_bare_mrays_per_s"] = to_d(g[2]);
    m[p + "_full_mrays_per_s"] = to_d(g[4]);
    m[p + "_full_over_bare"] = to_d(g[7]);
    m["lidar_full_over_bare"] = to_d(g[7]);
    m["lidar_bare_ms_per_sweep"] = to_d(g[3]);
    m["lidar_full_ms_per_sweep"] = to_d(g[5]);
    m["lidar_points_per_sweep"] = to_d(g[6]);
  }
}

void comm_latency(const std::string& out, nlohmann::json& m) {
  static const std::regex row(
      R"(^\s+(comm, ignore_own_samples|ddsperf ping/pong \(KS\))\s+mean\s+([0-9.]+) us\s+median\s+([0-9.]+) us\s+p90\s+([0-9.]+) us\s+p99\s+([0-9.]+) us)");
  static const std::regex ratio(
      R"(ratio comm\(ignore_own_samples\)/ddsperf: mean ([0-9.]+)\s+median ([0-9.]+)\s+p90 ([0-9.]+))");
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::smatch g;
    if (std::regex_search(line, g, row)) {
      const std::string p = std::string(g[1]).rfind("comm", 0) == 0 ? "comm" : "ddsperf";
      m[p + "_mean_us"] = to_d(g[2]);
      m[p + "_median_us"] = to_d(g[3]);
      m[p + "_p90_us"] = to_d(g[4]);
      m[p + "_p99_us"] = to_d(g[5]);
    } else if (std::regex_search(line, g, ratio)) {
      m["comm_over_ddsperf_mean"] = to_d(g[1]);
      m["comm_over_ddsperf_median"] = to_d(g[2]);
      m["comm_over_ddsperf_p90"] = to_d(g[3]);
    }
  }
}

void bridge(const std::string& out, nlohmann::json& m) {
  // "bridge libsumo   0.80   375.0   0.26x   0.40   0.30x"
  static const std::regex row(
      R"(^(sumo alone|bridge libsumo|bridge socket|bridge socket, 9 vars|libtracicpp\+subs|python traci\+subs)\s+([0-9.]+)\s+([0-9.]+)\s+([0-9.]+)x\s+([0-9.]+)\s+([0-9.]+)x)");
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::smatch g;
    if (!std::regex_search(line, g, row)) continue;
    std::string name = g[1];
    for (char& ch : name)
      if (ch == ' ' || ch == ',' || ch == '+') ch = '_';
    name = std::regex_replace(name, std::regex("_+"), "_");
    m[name + "_wall_s"] = to_d(g[2]);
    m[name + "_cpu_s"] = to_d(g[5]);
    if (name != "sumo_alone") {
      m[name + "_wall_x_sumo"] = to_d(g[4]);
      m[name + "_cpu_x_sumo"] = to_d(g[6]);
    }
  }
}

}  // namespace

std::vector<std::string> component_argv(const BenchCell& cell, const std::string& bin_dir,
                                        const std::string& self_binary, std::string& why) {
  const BenchComponent& c = cell.component;
  why.clear();
  if (c.name == "core_model")
    return {program(bin_dir, "bench_core_model", why), number(c, "frames", 5),
            number(c, "partners", 2), "core"};
  if (c.name == "raycast") return {program(bin_dir, "bench_raycast", why), "--quick"};
  if (c.name == "comm_latency") {
    // Its own domains (D, D+1, D+2): components run one at a time, never beside a run.
    std::vector<std::string> a{program(bin_dir, "bench_comm_latency", why),
                               "--seconds",
                               number(c, "seconds", 1),
                               "--no-security",
                               "--domain",
                               std::to_string(200 + ::getpid() % 25)};
    if (c.numbers.count("bytes")) a.insert(a.end(), {"--bytes", number(c, "bytes", 0)});
    return a;
  }
  if (c.name == "bridge") {
    const std::string script =
        (fs::path(COOPSIM_SOURCE_DIR) / "bench" / "sim_bridge" / "bridge_bench.sh").string();
    if (!fs::exists(script)) why = "bridge benchmark script " + script + " not found";
    const std::string light = (fs::path(self_binary).parent_path() / "coopsim").string();
    if (!executable(light) && why.empty()) why = "coopsim (the light binary) not found at " + light;
    return {"bash",     script,
            light,      program(bin_dir, "bench_libtraci_client", why),
            c.scenario, number(c, "steps", 600)};
  }
  why = "unknown component " + c.name;
  return {};
}

nlohmann::json component_metrics(const std::string& component, const std::string& out,
                                 std::string& why) {
  nlohmann::json m = nlohmann::json::object();
  const char* needed = "";
  if (component == "core_model") {
    core_model(out, m);
    needed = "model_wall_ms_per_agent";
  } else if (component == "raycast") {
    raycast(out, m);
    needed = "lidar_full_over_bare";
  } else if (component == "comm_latency") {
    comm_latency(out, m);
    needed = "comm_over_ddsperf_median";
  } else if (component == "bridge") {
    bridge(out, m);
    needed = "bridge_libsumo_cpu_x_sumo";
  }
  why.clear();
  if (!m.contains(needed))
    why = std::string("its output has no ") + needed +
          " (output format changed, or ddsperf / a "
          "client missing: see the cell's stdout)";
  return m;
}

}  // namespace coopsim::jobs::bench
