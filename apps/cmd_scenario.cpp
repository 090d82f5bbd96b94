// `coopsim scenario new`: generate an urban-grid scenario with SUMO's own tools.
// `coopsim scenario import-osm`: a scenario from an OpenStreetMap extract.
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/osm_import.hpp"
#include "coopsim/sim_bridge/scenario_gen.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"

namespace coopsim::cli {

namespace {

struct NewArgs {
  sim_bridge::ScenarioGenConfig gen;
  std::string heights;
};

void parse_heights(const std::string& text, sim_bridge::ScenarioGenConfig& c) {
  const auto comma = text.find(',');
  if (comma == std::string::npos)
    throw UsageError("--building-height", "expected MIN,MAX, got '" + text + "'");
  try {
    size_t u1 = 0, u2 = 0;
    const std::string a = text.substr(0, comma), b = text.substr(comma + 1);
    c.building_min_m = std::stod(a, &u1);
    c.building_max_m = std::stod(b, &u2);
    if (u1 != a.size() || u2 != b.size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw UsageError("--building-height", "expected two numbers MIN,MAX, got '" + text + "'");
  }
}

void run_new(NewArgs& a) {
  if (!a.heights.empty()) parse_heights(a.heights, a.gen);
  try {
    a.gen.validate();
  } catch (const Error& e) {
    throw UsageError("", e.what());  // what() already names the option
  }
  sim_bridge::generate_scenario(a.gen);
  // The manifest must load with the one loader every subcommand uses.
  const std::string manifest = a.gen.out_dir + "/scenario.yaml";
  const auto m = sim_bridge::load_scenario(manifest);
  std::cout << "wrote " << manifest << " (sumocfg " << m.sumocfg_path << ", " << m.duration_steps
            << " steps of " << m.step_length_s << " s)\n";
}

struct ImportArgs {
  sim_bridge::OsmImportConfig cfg;
  double cav_rate = 0.0;
  bool cav_rate_given = false;
};

void run_import(ImportArgs& a) {
  if (a.cav_rate_given) a.cfg.cav_rate = a.cav_rate;
  try {
    a.cfg.validate();
  } catch (const Error& e) {
    throw UsageError("", e.what());  // what() already names the option
  }
  const auto r = sim_bridge::import_osm(a.cfg, [](const std::string& line) {
    std::cout << "import-osm " << line << "\n" << std::flush;
  });
  for (const auto& t : r.ignored_height_tags)
    std::cerr << "coopsim: warning: building " << t << " is not a height, ignored\n";
  const auto m = sim_bridge::load_scenario(r.manifest_path);
  std::cout << "wrote " << r.manifest_path << " (sumocfg " << m.sumocfg_path << ", "
            << m.duration_steps << " steps of " << m.step_length_s << " s)\n";
}

void add_import_osm(CLI::App& scenario) {
  auto* sub = scenario.add_subcommand(
      "import-osm", "Import an OpenStreetMap extract (netconvert + polyconvert + randomTrips.py)");
  auto a = std::make_shared<ImportArgs>();
  auto& c = a->cfg;
  sub->add_option("FILE", c.osm_path, "OSM XML extract (.osm or .osm.gz)")->required();
  sub->add_option("--out", c.out_dir, "output folder (its name is the scenario name)")->required();
  auto* rate =
      sub->add_option("--cav-rate", a->cav_rate, "CAV penetration rate in (0, 1] (cavs mode: rate)")
          ->each([a](const std::string&) { a->cav_rate_given = true; });
  sub->add_option("--cavs", c.cav_count, "without --cav-rate: the first N vehicles are CAVs")
      ->capture_default_str()
      ->excludes(rate);
  sub->add_option("--demand", c.demand_veh_per_hour, "background vehicles per hour")
      ->capture_default_str();
  sub->add_option("--duration-steps", c.duration_steps, "steps of 0.1 s")->capture_default_str();
  sub->add_option("--seed", c.seed, "seed for SUMO tools, SUMO and the CAV draw")
      ->capture_default_str();
  sub->callback([a] { run_import(*a); });
}

}  // namespace

void add_scenario_command(CLI::App& app) {
  auto* scenario = app.add_subcommand("scenario", "Create scenarios");
  scenario->require_subcommand(1);
  auto* sub = scenario->add_subcommand(
      "new", "Generate an urban grid scenario (netgenerate + randomTrips.py)");
  auto a = std::make_shared<NewArgs>();
  auto& g = a->gen;
  sub->add_option("--out", g.out_dir, "output folder (its name is the scenario name)")->required();
  sub->add_option("--grid", g.grid_n, "junctions per side")->capture_default_str();
  sub->add_option("--block-m", g.block_m, "junction spacing in metres")->capture_default_str();
  sub->add_option("--lanes", g.lanes, "lanes per direction")->capture_default_str();
  sub->add_option("--building-height", a->heights,
                  "MIN,MAX building height in metres (default 8,30)");
  sub->add_option("--demand", g.demand_veh_per_hour, "background vehicles per hour")
      ->capture_default_str();
  sub->add_option("--duration-steps", g.duration_steps, "steps of 0.1 s")->capture_default_str();
  sub->add_option("--seed", g.seed, "seed for SUMO tools and buildings")->capture_default_str();
  sub->add_option("--cavs", g.cav_count, "CAV cars")->capture_default_str();
  sub->add_option("--cav-layout", g.cav_layout,
                  "convoy: the CAVs share one long route, a headway apart (they talk most of "
                  "the time); spread: each its own trip (they seldom meet)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, sim_bridge::CavLayout>{{"convoy", sim_bridge::CavLayout::kConvoy},
                                                       {"spread", sim_bridge::CavLayout::kSpread}},
          CLI::ignore_case));
  sub->add_option("--convoy-headway", g.convoy_headway_s, "s between a convoy's departures")
      ->capture_default_str();
  sub->callback([a] { run_new(*a); });
  add_import_osm(*scenario);
}

}  // namespace coopsim::cli
