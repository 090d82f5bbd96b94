// `scenario import-osm`: check the input, run the SUMO tools, write the scenario.
// Five stages, each reported with its duration: check, netconvert, polyconvert,
// randomTrips, write. Everything written is byte-identical for the same inputs.
#include "coopsim/sim_bridge/osm_import.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/net_model.hpp"
#include "osm_import_steps.hpp"
#include "scenario_gen_files.hpp"
#include "scenario_gen_process.hpp"

namespace fs = std::filesystem;

namespace coopsim::sim_bridge {

namespace {

constexpr int kStages = 5;

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string shortest(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The manifest is `scenario new`'s (lidar, connectivity, splits from one writer) with
// its cavs line replaced by the import's selection.
void write_import_manifest(const std::string& path, const detail::ManifestText& m,
                           const OsmImportConfig& c) {
  detail::write_manifest(path, m);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  in.close();
  std::string s = text.str();
  const std::string from = "cavs: {mode: count, count: 0}\n";
  const size_t at = s.find(from);
  if (at == std::string::npos) throw Error(path, "manifest writer has no cavs line to replace");
  const std::string cavs =
      c.cav_rate ? "cavs: {mode: rate, rate: " + shortest(*c.cav_rate) +
                       ", seed: " + std::to_string(c.seed) + "}\n"
                 : "cavs: {mode: count, count: " + std::to_string(c.cav_count) + "}\n";
  s.replace(at, from.size(), cavs);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << s;
  if (!out) throw Error(path, "cannot write");
}

}  // namespace

void OsmImportConfig::validate() const {
  auto bad = [](const std::string& opt, const std::string& why) {
    throw Error("scenario import-osm " + opt, why);
  };
  if (osm_path.empty()) bad("FILE", "an OSM XML file is required");
  if (out_dir.empty()) bad("--out", "an output folder is required");
  if (cav_rate && !(*cav_rate > 0.0 && *cav_rate <= 1.0))
    bad("--cav-rate", "CAV penetration rate must be in (0, 1]");
  if (cav_count < 0 || cav_count > 100) bad("--cavs", "must be in [0, 100]");
  if (!(demand_veh_per_hour >= 60.0 && demand_veh_per_hour <= 20000.0))
    bad("--demand", "vehicles per hour must be in [60, 20000]");
  if (duration_steps < 10 || duration_steps > 100000)
    bad("--duration-steps", "must be in [10, 100000]");
  if (!(step_s >= 0.01 && step_s <= 1.0)) bad("step_s", "must be in [0.01, 1] s");
}

OsmImportReport import_osm(const OsmImportConfig& cin,
                           const std::function<void(const std::string&)>& progress) {
  cin.validate();
  OsmImportConfig c = cin;
  detail::ImportPaths p;
  p.dir = fs::path(c.out_dir);
  p.name = c.name.empty() ? p.dir.lexically_normal().filename().string() : c.name;
  if (p.name.empty() || p.name == "." || p.name == "..") p.name = "scenario";
  const char* env = std::getenv("SUMO_HOME");
  p.sumo_home = !c.sumo_home.empty() ? c.sumo_home : env && *env ? env : "/usr/share/sumo";

  OsmImportReport r;
  int stage_no = 0;
  auto stage = [&](const std::string& name, const std::function<std::string()>& work) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string summary = work();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.stages.push_back({name, s});
    if (progress) {
      progress("[" + std::to_string(++stage_no) + "/" + std::to_string(kStages) + "] " + name +
               ": " + summary + " (" + fixed(s, 2) + " s)");
    }
  };

  stage("check", [&] {
    r.scan = scan_osm(c.osm_path);
    detail::check_tools(p);
    std::error_code ec;
    fs::create_directories(p.dir, ec);
    if (ec) throw Error(c.out_dir, "cannot create output folder: " + ec.message());
    return std::to_string(r.scan.nodes) + " nodes, " + std::to_string(r.scan.drivable_ways) +
           " drivable ways, " + std::to_string(r.scan.buildings) + " buildings in " +
           fs::path(c.osm_path).filename().string();
  });

  double diagonal_m = 0.0;
  stage("netconvert", [&] {
    detail::run_netconvert(c.osm_path, c.seed, p);
    detail::strip_header_comments(p.path(".net.xml"));
    RoadNet net;
    try {
      net = read_net(p.path(".net.xml"));
    } catch (const Error& e) {
      throw Error(c.osm_path, std::string("no usable road network after netconvert: ") + e.what());
    }
    r.edges = net.normal_edge_count();
    for (const NetEdge& e : net.edges) {
      if (e.function.empty()) r.lanes += static_cast<int>(e.lanes.size());
    }
    r.junctions = static_cast<int>(net.junctions.size());
    for (const NetJunction& j : net.junctions)
      r.traffic_lights += j.type.rfind("traffic_light", 0) == 0;
    if (r.edges == 0) throw Error(c.osm_path, "no drivable roads left after netconvert");
    const double* b = net.location.conv_boundary;
    diagonal_m = std::hypot(b[2] - b[0], b[3] - b[1]);
    return std::to_string(r.edges) + " edges, " + std::to_string(r.lanes) + " lanes, " +
           std::to_string(r.junctions) + " junctions, " + std::to_string(r.traffic_lights) +
           " traffic lights";
  });

  stage("polyconvert", [&] {
    detail::run_polyconvert(c.osm_path, p);
    detail::strip_header_comments(p.path(".poly.xml"));
    detail::write_building_heights(p.path(".poly.xml"), r.scan, r);
    return std::to_string(r.buildings) + " buildings, heights from tag " +
           std::to_string(r.heights_from_tag) + ", from levels " +
           std::to_string(r.heights_from_levels) + ", default " +
           std::to_string(r.heights_default) +
           (r.ignored_height_tags.empty()
                ? std::string()
                : ", " + std::to_string(r.ignored_height_tags.size()) + " unusable tags");
  });

  const double duration_s = c.duration_steps * c.step_s;
  stage("randomTrips", [&] {
    std::ofstream(p.path(".vtypes.add.xml"), std::ios::binary | std::ios::trunc)
        << detail::vtypes_xml();
    // Pre-fill: what a warmed-up town holds after ~30 s, inserted in the first 3 s at
    // random positions; then the background flow, mostly through traffic (fringe).
    const int fill = static_cast<int>(c.demand_veh_per_hour * 30.0 / 3600.0);
    if (fill > 0) {
      r.fill_trips = detail::run_random_trips(
          {"fill", c.seed + 2, 0.0, 3.0, 3.0 / fill, 1.0, 0.1 * diagonal_m, true}, p);
    }
    r.traffic_trips =
        detail::run_random_trips({"traffic", c.seed, 0.0, duration_s,
                                  3600.0 / c.demand_veh_per_hour, 5.0, 0.25 * diagonal_m, false},
                                 p);
    return std::to_string(r.fill_trips) + " pre-fill + " + std::to_string(r.traffic_trips) +
           " traffic trips (validated)";
  });

  stage("write", [&] {
    std::vector<std::string> routes;
    if (r.fill_trips > 0) routes.push_back(p.file(".fill.trips.xml"));
    routes.push_back(p.file(".traffic.trips.xml"));
    detail::write_sumocfg(
        p.path(".sumocfg"),
        {p.file(".net.xml"), routes, {p.file(".vtypes.add.xml"), p.file(".poly.xml")}}, c.step_s,
        c.duration_steps, c.seed);
    detail::ManifestText m;
    m.name = p.name;
    m.description = "Imported by coopsim scenario import-osm from " +
                    fs::path(c.osm_path).filename().string() + ": " + std::to_string(r.edges) +
                    " edges, " + std::to_string(r.buildings) + " buildings, seed " +
                    std::to_string(c.seed) + ".";
    m.sumocfg = p.file(".sumocfg");
    m.step_s = c.step_s;
    m.duration_steps = c.duration_steps;
    m.seed = c.seed;
    r.manifest_path = (p.dir / "scenario.yaml").string();
    write_import_manifest(r.manifest_path, m, c);
    return p.file(".sumocfg") + ", scenario.yaml";
  });
  return r;
}

}  // namespace coopsim::sim_bridge
