#pragma once
// Helpers of the run tests: a small, fast run config (2 CAVs, vlp32 with 180 azimuth
// steps, few steps) and a DDS domain per test for the distributed ones (embedded runs
// are isolated by their own unique discovery tag).
#include <nlohmann/json.hpp>

#include <atomic>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "coopsim/agent/run_config.hpp"
#include "coopsim/jobs/run.hpp"
#include "coopsim/test_support/files.hpp"
#include "coopsim/test_support/paths.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::jobs::testing {

using agent::RunConfig;
using test_support::read_json;
using test_support::read_jsonl;

inline std::string urban_grid() {
  return test_support::scenario_manifest("urban_grid");
}

inline std::string fresh_dir(const std::string& name) {
  return test_support::fresh_dir("jobs", name);
}

// A manifest over urban_grid's traffic whose two CAVs meet early: cav0 (from step 1)
// and fill11 (from step 18, ~38 m from cav0, closing). `connectivity` is the block's
// body (YAML flow map), e.g. "{range_m: 70}".
inline std::string pair_manifest(const std::string& dir,
                                 const std::string& connectivity = "{range_m: 70}") {
  const std::string path = dir + "/pair.yaml";
  std::ofstream(path) << "name: urban_grid_pair\n"
                      << "sumocfg: " << COOPSIM_SOURCE_DIR
                      << "/scenarios/urban_grid/urban_grid.sumocfg\n"
                      << "step_length_s: 0.1\nduration_steps: 600\nseed: 42\n"
                      << "cavs: {mode: ids, ids: [cav0, fill11]}\nlidar: {preset: vlp32}\n"
                      << "connectivity: " << connectivity << "\n";
  return path;
}

// Domains 190-229 belong to tests/jobs and tests/agent (comm's tests use 101-122).
inline RunConfig small_run(const std::string& name, std::uint32_t domain, int steps = 24,
                           const std::string& connectivity = "{range_m: 70}") {
  RunConfig c;
  c.out_dir = fresh_dir(name);
  c.scenario = pair_manifest(c.out_dir, connectivity);
  c.steps = steps;
  c.lidar_preset = "vlp32";
  c.azimuth_steps = 180;
  c.domain_id = domain;
  c.png_frames = 0;
  c.progress = false;
  c.threads = 2;
  return c;
}

// Link outcomes of every connectivity.jsonl line.
inline std::map<std::string, int> outcomes(const std::string& dir) {
  std::map<std::string, int> n;
  for (const auto& line : read_jsonl(dir + "/connectivity.jsonl"))
    for (const auto& l : line["links"]) ++n[l["outcome"].get<std::string>()];
  return n;
}

// Runs `c` embedded while `beside(done)` runs in a thread of its own (a rogue writer, an
// impostor, a wire counter); `done` turns true when the run has ended, also by an
// exception, and the thread is joined before this returns or rethrows.
template <class Beside>
nlohmann::json run_embedded_beside(const RunConfig& c, Beside beside) {
  std::atomic<bool> done{false};
  std::thread side([&] { beside(done); });
  struct JoinAtEnd {
    std::atomic<bool>& done;
    std::thread& side;
    ~JoinAtEnd() {
      done = true;
      side.join();
    }
  } join{done, side};
  return run_embedded(c);
}

}  // namespace coopsim::jobs::testing
