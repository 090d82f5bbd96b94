// `coopsim scenario new`: generate an urban-grid scenario with SUMO's own tools.
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "coopsim/common/error.hpp"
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
  sub->add_option("--cavs", g.cav_count, "CAV cars departing at 0, 1, ... s")
      ->capture_default_str();
  sub->callback([a] { run_new(*a); });
}

}  // namespace coopsim::cli
