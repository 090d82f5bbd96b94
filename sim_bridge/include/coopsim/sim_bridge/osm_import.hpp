#pragma once
// `coopsim scenario import-osm`: a scenario from an OpenStreetMap extract in one call.
// netconvert imports the roads (passenger-car edges only, roundabouts, ramps, joined
// junctions, signals from the OSM nodes), polyconvert the building footprints, and
// randomTrips.py (--validate) a pre-fill and the background traffic; we add the
// building heights, the vTypes, the .sumocfg and the scenario.yaml.
//
// Building heights, written as the `height` param the static world reads
// (poly_reader.cpp): the OSM `height` tag (metres; "12 m" and feet are converted),
// else `building:levels` x PolyConfig::metres_per_level; a building without a usable
// tag gets no param, so the reader's type default (PolyConfig) is the one default.
//
// Errors (coopsim::Error): bad options and bad input (missing file, not OSM XML, no
// drivable roads, a tool not installed) are reported before any tool runs; a tool
// that fails is named with its exit status and the tail of its log. Each tool's log
// stays in out_dir (netconvert.log, polyconvert.log, randomTrips.*.log).
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace coopsim::sim_bridge {

struct OsmImportConfig {
  std::string osm_path;                 // .osm (OSM XML); .osm.gz works too
  std::string out_dir;                  // created if missing
  std::string name;                     // default: the out_dir's folder name
  std::optional<double> cav_rate;       // set: cavs {mode: rate} in (0, 1]
  int cav_count = 5;                    // else cavs {mode: count} [0, 100]
  double demand_veh_per_hour = 1800.0;  // background traffic [60, 20000]
  int duration_steps = 600;             // [10, 100000]
  double step_s = 0.1;                  // [0.01, 1]
  std::uint64_t seed = 42;              // SUMO tools, SUMO run and the CAV draw
  std::string sumo_home;                // default: $SUMO_HOME, else /usr/share/sumo

  void validate() const;  // throws coopsim::Error("scenario import-osm <option>", ...)
};

// What the OSM file holds, read before any tool runs.
struct OsmScan {
  int nodes = 0, ways = 0, relations = 0;
  int drivable_ways = 0;  // highway=motorway ... living_street (what cars may use)
  int buildings = 0;      // ways and multipolygon relations tagged building=*
  struct BuildingTags {
    std::string height, levels;  // raw `height`, `building:levels` values ("" if absent)
  };
  std::map<std::string, BuildingTags> building_tags;  // by OSM id ("5001")
};

// Reads and checks an OSM XML file; throws coopsim::Error("<path>", ...) with a
// one-line cause when it is missing, not XML, not <osm> or has no drivable road.
OsmScan scan_osm(const std::string& osm_path);

// An OSM `height` value in metres: "12", "12.5", "12 m", "12m", "40 ft", "40'", "12'6\"";
// nullopt for anything else (ranges, lists, other units, <= 0).
std::optional<double> parse_osm_height_m(const std::string& value);
// An OSM `building:levels` value (> 0, may be fractional); nullopt otherwise.
std::optional<double> parse_osm_levels(const std::string& value);

struct OsmImportStage {
  std::string name;
  double seconds = 0.0;
};

struct OsmImportReport {
  std::string manifest_path;
  OsmScan scan;
  std::vector<OsmImportStage> stages;
  int edges = 0, lanes = 0, junctions = 0, traffic_lights = 0;  // normal edges, their lanes
  int buildings = 0;                                            // building polygons written
  int heights_from_tag = 0, heights_from_levels = 0, heights_default = 0;
  std::vector<std::string> ignored_height_tags;  // "way 12: height='tall'" per bad value
  int fill_trips = 0, traffic_trips = 0;         // after randomTrips --validate
};

// Runs the import; `progress` gets one line per finished stage, with its duration.
OsmImportReport import_osm(const OsmImportConfig& config,
                           const std::function<void(const std::string&)>& progress = {});

}  // namespace coopsim::sim_bridge
