#pragma once
// Writers for the generator's own files (private to sim_bridge).
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/sim_bridge/poly_model.hpp"

namespace coopsim::sim_bridge::detail {

std::string vtypes_xml();
// Reads the one trip randomTrips drew into `drawn` and writes `count` copies of it
// (cav0, cav1, ...) departing `headway_s` apart: the CAV convoy.
void write_convoy_trips(const std::string& drawn, const std::string& out, int count,
                        double headway_s);
void write_buildings(const std::string& path, const std::vector<Building>& buildings);

struct SumocfgFiles {
  std::string net_file;
  std::vector<std::string> route_files, additional_files;  // relative to the .sumocfg
};
void write_sumocfg(const std::string& path, const SumocfgFiles& files, double step_s,
                   int duration_steps, std::uint64_t seed);

struct ManifestText {
  std::string name, description, sumocfg;
  double step_s = 0.1;
  int duration_steps = 600;
  std::uint64_t seed = 42;
  std::vector<std::string> cav_ids;
};
void write_manifest(const std::string& path, const ManifestText& m);

}  // namespace coopsim::sim_bridge::detail
