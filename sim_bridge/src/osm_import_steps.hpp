#pragma once
// The steps of `scenario import-osm` (private to sim_bridge): the SUMO tools with
// their options, and our fix-ups of their output.
#include <cstdint>
#include <filesystem>
#include <string>

#include "coopsim/sim_bridge/osm_import.hpp"

namespace coopsim::sim_bridge::detail {

// Where the import writes: <dir>/<name><suffix>, logs as <dir>/<tool>.log.
struct ImportPaths {
  std::filesystem::path dir;
  std::string name, sumo_home;
  std::string file(const std::string& suffix) const { return name + suffix; }
  std::string path(const std::string& suffix) const { return (dir / file(suffix)).string(); }
  std::string log(const std::string& tool) const { return (dir / (tool + ".log")).string(); }
};

// Throws coopsim::Error naming what is missing (netconvert, polyconvert, python3 in
// PATH, randomTrips.py and the type maps under sumo_home), before any tool runs.
void check_tools(const ImportPaths& p);

void run_netconvert(const std::string& osm_path, std::uint64_t seed, const ImportPaths& p);
void run_polyconvert(const std::string& osm_path, const ImportPaths& p);

// One randomTrips.py --validate call writing <name>.<kind>.trips.xml; returns its
// number of trips (vTypes copied in by duarouter dropped, see drop_inline_vtypes).
struct TripsJob {
  std::string kind;  // "fill" or "traffic": file, log and vehicle id prefix
  std::uint64_t seed = 42;
  double begin_s = 0.0, end_s = 0.0, period_s = 1.0;
  double fringe_factor = 1.0, min_distance_m = 0.0;
  bool random_departpos = false;
};
int run_random_trips(const TripsJob& job, const ImportPaths& p);

// duarouter (randomTrips --validate) copies the vTypes it drew from the `mixed`
// distribution into the trips file; SUMO refuses them next to the vtypes file that
// defines them, so they go. Returns the number of trips left.
int drop_inline_vtypes(const std::string& trips_path);

// Gives every building <poly> of polyconvert's output the `height` param (metres)
// its OSM tags imply (see osm_import.hpp) and counts the sources into `report`.
void write_building_heights(const std::string& poly_path, const OsmScan& scan,
                            OsmImportReport& report);

}  // namespace coopsim::sim_bridge::detail
