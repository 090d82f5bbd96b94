#pragma once
// `coopsim scenario new`: a complete urban-grid scenario from SUMO's own tools.
// netgenerate builds the grid net, randomTrips.py the traffic and the CAV trips; we
// write the building footprints of the city blocks (.poly.xml, some L-shaped), the
// vTypes (real car/van/truck/bus sizes), the .sumocfg and the scenario.yaml.
// Every written file is byte-identical for a given config (SUMO's generated-on
// header comments are stripped), so generated scenarios can be committed and diffed.
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/sim_bridge/poly_model.hpp"

namespace coopsim::sim_bridge {

// How the generated CAVs travel: one convoy on a shared route (they talk to each
// other most of the time) or each on its own trip (they seldom meet).
enum class CavLayout { kConvoy, kSpread };

struct ScenarioGenConfig {
  std::string out_dir;
  std::string name;                                    // default: the out_dir's folder name
  int grid_n = 5;                                      // junctions per side [2, 30]
  double block_m = 100.0;                              // junction spacing [40, 500]
  int lanes = 2;                                       // lanes per direction [1, 4]
  double building_min_m = 8.0, building_max_m = 30.0;  // height range, 0 < min <= max <= 300
  double demand_veh_per_hour = 2400.0;                 // background traffic [60, 20000]
  int duration_steps = 600;                            // [10, 100000]
  double step_s = 0.1;
  std::uint64_t seed = 42;
  int cav_count = 5;  // CAV cars [0, 100]
  CavLayout cav_layout = CavLayout::kConvoy;
  double convoy_headway_s = 1.5;  // departures of a convoy's CAVs [0.5, 30]
  double setback_m = 4.0;  // building front from the kerb (sidewalk) [0, 30]
  std::string sumo_home;   // default: $SUMO_HOME, else /usr/share/sumo

  void validate() const;  // throws coopsim::Error("scenario new", ...)
};

// Generates the scenario into out_dir (created if missing). Throws coopsim::Error
// with the failing tool's command and output tail when netgenerate/randomTrips fail.
void generate_scenario(const ScenarioGenConfig& config);

// The building lots of the grid's blocks (exposed for tests and for other layouts).
std::vector<Building> grid_buildings(const ScenarioGenConfig& config);

}  // namespace coopsim::sim_bridge
