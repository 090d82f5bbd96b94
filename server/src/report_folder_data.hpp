#pragma once
// What the folder report reads from a `coopsim run` output folder, reduced per step.
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace coopsim::server {

// One step's figures over the CAVs that reported in it.
struct FolderStep {
  double step = 0;
  int agents = 0;          // timings.jsonl lines of the step
  double agent_ms = 0;     // mean over agents of the sum of their stage times
  double raycast_ms = -1;  // raycast_all_ms (one value per step); -1: none
  int perceptions = 0;     // perception.jsonl lines of the step
  double kb_out = 0;       // mean bytes_out / 1000 over the CAVs that sent
  int senders = 0;
  double partners = 0;  // mean partners used per CAV
  long tp50 = 0, fp50 = 0, gt_visible = 0;
  int links = 0, delivered = 0;  // connectivity.jsonl
};

struct FolderRun {
  std::string dir, label;  // label: "<folder name> (<method>)"
  nlohmann::json summary;
  std::map<double, FolderStep> steps;
  std::map<std::string, double> stage_mean_ms;  // every *_ms key of timings.jsonl
  std::map<std::string, long> link_outcomes;    // connectivity.jsonl, over the run
  long timing_lines = 0, perception_lines = 0, connectivity_lines = 0;
  std::vector<std::string> missing;  // .jsonl files that were not there
};

// Reads the folder; Error naming the file for a missing summary.json or a bad line.
FolderRun load_folder_run(const std::string& dir);

}  // namespace coopsim::server
