// The urban-grid generator: SUMO's tools for net and traffic, our code for the rest.
#include "coopsim/sim_bridge/scenario_gen.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "coopsim/common/error.hpp"
#include "coopsim/common/output_dir.hpp"
#include "scenario_gen_files.hpp"
#include "scenario_gen_process.hpp"

namespace fs = std::filesystem;

namespace coopsim::sim_bridge {

void ScenarioGenConfig::validate() const {
  auto bad = [](const std::string& opt, const std::string& why) {
    throw Error("scenario new " + opt, why);
  };
  if (out_dir.empty()) bad("--out", "an output folder is required");
  if (grid_n < 2 || grid_n > 30) bad("--grid", "junctions per side must be in [2, 30]");
  if (!(block_m >= 40.0 && block_m <= 500.0))
    bad("--block-m", "block length must be in [40, 500] m");
  if (lanes < 1 || lanes > 4) bad("--lanes", "lanes per direction must be in [1, 4]");
  if (!(building_min_m > 0.0 && building_min_m <= building_max_m && building_max_m <= 300.0)) {
    bad("--building-height", "need 0 < MIN <= MAX <= 300 m");
  }
  if (!(demand_veh_per_hour >= 60.0 && demand_veh_per_hour <= 20000.0)) {
    bad("--demand", "vehicles per hour must be in [60, 20000]");
  }
  if (duration_steps < 10 || duration_steps > 100000)
    bad("--duration-steps", "must be in [10, 100000]");
  if (!(step_s >= 0.01 && step_s <= 1.0)) bad("step_s", "must be in [0.01, 1] s");
  if (cav_count < 0 || cav_count > 100) bad("cav_count", "must be in [0, 100]");
  if (!(setback_m >= 0.0 && setback_m <= 30.0)) bad("setback_m", "must be in [0, 30] m");
  if (!(convoy_headway_s >= 0.5 && convoy_headway_s <= 30.0))
    bad("--convoy-headway", "must be in [0.5, 30] s");
  if (2 * (lanes * 3.2 + setback_m) + 16.0 > block_m) {
    bad("--block-m", "blocks of " + std::to_string(block_m) +
                         " m leave no room for buildings with " + std::to_string(lanes) +
                         " lanes per direction");
  }
}

void generate_scenario(const ScenarioGenConfig& cin) {
  cin.validate();
  ScenarioGenConfig c = cin;
  if (c.name.empty()) c.name = fs::path(c.out_dir).lexically_normal().filename().string();
  if (c.name.empty() || c.name == "." || c.name == "..") c.name = "scenario";
  if (c.sumo_home.empty()) {
    const char* env = std::getenv("SUMO_HOME");
    c.sumo_home = env && *env ? env : "/usr/share/sumo";
  }
  const std::string random_trips = (fs::path(c.sumo_home) / "tools" / "randomTrips.py").string();
  if (!fs::exists(random_trips))
    throw Error(random_trips, "randomTrips.py not found (set SUMO_HOME)");
  std::error_code ec;  // for removing a temporary below
  create_output_dir(c.out_dir);
  const fs::path dir(c.out_dir);
  const std::string log = (dir / ".generate.log").string();
  auto file = [&](const std::string& suffix) { return c.name + suffix; };
  auto path = [&](const std::string& suffix) { return (dir / file(suffix)).string(); };

  detail::run_tool({"netgenerate",
                    "--grid",
                    "--grid.number",
                    std::to_string(c.grid_n),
                    "--grid.length",
                    std::to_string(c.block_m),
                    "--default.lanenumber",
                    std::to_string(c.lanes),
                    "--default.lanewidth",
                    "3.2",
                    "--default.speed",
                    "13.89",
                    "--default-junction-type",
                    "traffic_light",
                    "--no-turnarounds",
                    "true",
                    "--junctions.corner-detail",
                    "5",
                    "--seed",
                    std::to_string(c.seed),
                    "--output-file",
                    path(".net.xml")},
                   log);
  detail::strip_header_comments(path(".net.xml"));

  {
    std::ofstream(path(".vtypes.add.xml"), std::ios::binary | std::ios::trunc)
        << detail::vtypes_xml();
  }
  detail::write_buildings(path(".poly.xml"), grid_buildings(c));

  const double duration_s = c.duration_steps * c.step_s;
  const double extent_m = (c.grid_n - 1) * c.block_m;
  std::vector<std::string> routes;
  std::vector<std::string> cav_ids;
  if (c.cav_count > 0) {
    // CAVs. Spread: cars departing at 0, 1, ... s on their own trips across most of
    // the grid (they seldom meet: at 70 m range a CAV hears a partner a few % of the
    // time). Convoy (default): one trip, drawn the same way but through 4 random
    // intermediate edges so it lasts, driven by every CAV one headway apart, so the
    // CAVs travel within talking range of each other, as a cooperative-perception
    // scenario needs, and still meet traffic lights and cross traffic.
    const bool convoy = c.cav_layout == CavLayout::kConvoy;
    const std::string drawn = convoy ? path(".cavs.drawn.xml") : path(".cavs.trips.xml");
    std::vector<std::string> args = {"python3",
                                     random_trips,
                                     "-n",
                                     path(".net.xml"),
                                     "-o",
                                     drawn,
                                     "--seed",
                                     std::to_string(c.seed + 1),
                                     "-b",
                                     "0",
                                     "-e",
                                     std::to_string(convoy ? 1 : c.cav_count),
                                     "-p",
                                     "1",
                                     "--prefix",
                                     "cav",
                                     "--min-distance",
                                     std::to_string(0.6 * extent_m),
                                     "--fringe-factor",
                                     "1",
                                     "--trip-attributes",
                                     "type=\"car\" departLane=\"best\" departSpeed=\"max\""};
    if (convoy) args.insert(args.end(), {"--intermediate", "4"});
    detail::run_tool(args, log);
    if (convoy) {
      detail::write_convoy_trips(drawn, path(".cavs.trips.xml"), c.cav_count, c.convoy_headway_s);
      fs::remove(drawn, ec);
    } else {
      detail::strip_header_comments(path(".cavs.trips.xml"));
    }
    routes.push_back(file(".cavs.trips.xml"));
    for (int i = 0; i < c.cav_count; ++i) cav_ids.push_back("cav" + std::to_string(i));
  }
  // Pre-fill: the vehicles a warmed-up net would hold after ~30 s, inserted in the
  // first 3 s at random positions, so the run does not start on empty streets.
  const int fill = static_cast<int>(c.demand_veh_per_hour * 30.0 / 3600.0);
  if (fill > 0) {
    detail::run_tool({"python3",
                      random_trips,
                      "-n",
                      path(".net.xml"),
                      "-o",
                      path(".fill.trips.xml"),
                      "--seed",
                      std::to_string(c.seed + 2),
                      "-b",
                      "0",
                      "-e",
                      "3",
                      "-p",
                      std::to_string(3.0 / fill),
                      "--prefix",
                      "fill",
                      "--random-departpos",
                      "--fringe-factor",
                      "1",
                      "--trip-attributes",
                      "type=\"mixed\" departLane=\"best\" departSpeed=\"max\""},
                     log);
    detail::strip_header_comments(path(".fill.trips.xml"));
    routes.push_back(file(".fill.trips.xml"));
  }
  detail::run_tool({"python3",
                    random_trips,
                    "-n",
                    path(".net.xml"),
                    "-o",
                    path(".traffic.trips.xml"),
                    "--seed",
                    std::to_string(c.seed),
                    "-b",
                    "0",
                    "-e",
                    std::to_string(duration_s),
                    "--insertion-rate",
                    std::to_string(c.demand_veh_per_hour),
                    "--prefix",
                    "veh",
                    "--fringe-factor",
                    "5",
                    "--min-distance",
                    std::to_string(0.3 * extent_m),
                    "--trip-attributes",
                    "type=\"mixed\" departLane=\"best\" departSpeed=\"max\""},
                   log);
  detail::strip_header_comments(path(".traffic.trips.xml"));
  routes.push_back(file(".traffic.trips.xml"));

  detail::write_sumocfg(path(".sumocfg"),
                        {file(".net.xml"), routes, {file(".vtypes.add.xml"), file(".poly.xml")}},
                        c.step_s, c.duration_steps, c.seed);
  detail::ManifestText m;
  m.name = c.name;
  m.description = "Generated by coopsim scenario new: " + std::to_string(c.grid_n) + "x" +
                  std::to_string(c.grid_n) + " grid, " +
                  std::to_string(static_cast<int>(c.block_m)) + " m blocks, " +
                  std::to_string(c.lanes) + " lane(s) per direction, seed " +
                  std::to_string(c.seed) + ".";
  m.sumocfg = file(".sumocfg");
  m.step_s = c.step_s;
  m.duration_steps = c.duration_steps;
  m.seed = c.seed;
  m.cav_ids = cav_ids;
  detail::write_manifest((dir / "scenario.yaml").string(), m);
  fs::remove(log, ec);
}

}  // namespace coopsim::sim_bridge
