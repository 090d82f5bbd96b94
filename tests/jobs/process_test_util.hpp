#pragma once
// Child processes of the distributed-run tests: the real `coopsim` binary spawned with
// its output in a log file, its exit code, and perception.jsonl keyed by (step, agent).
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "coopsim/test_support/process.hpp"
#include "run_test_util.hpp"

namespace coopsim::jobs::testing {

using test_support::scaled;
using test_support::spawn;
using test_support::time_scale;
using test_support::wait_code;

inline const std::string& coopsim_bin() {
  return test_support::coopsim_binary();
}

// `coopsim agent MANIFEST --cavs CAV --steps N --out DIR` with the deadlines scaled
// (time_scale()); callers append their DDS and model options.
inline std::vector<std::string> agent_args(const std::string& bin, const std::string& manifest,
                                           const std::string& cav, int steps,
                                           const std::string& out_dir, int idle_timeout_s,
                                           int gather_timeout_ms = 1000) {
  return {bin,
          "agent",
          manifest,
          "--cavs",
          cav,
          "--steps",
          std::to_string(steps),
          "--out",
          out_dir,
          "--idle-timeout-s",
          scaled(idle_timeout_s),
          "--gather-timeout-ms",
          scaled(gather_timeout_ms)};
}

// The bridge options every distributed test passes after its mode (`bridge` or its alias
// `run --external-agents`): process count, steps, output folder, no pictures, no
// progress line, the barrier's deadline scaled (time_scale()).
inline std::vector<std::string> bridge_args(int agent_processes, int steps,
                                            const std::string& out_dir, int ready_timeout_ms) {
  return {"--agent-processes",
          std::to_string(agent_processes),
          "--steps",
          std::to_string(steps),
          "--out",
          out_dir,
          "--png-frames",
          "0",
          "--no-progress",
          "--ready-timeout-ms",
          scaled(ready_timeout_ms)};
}

inline std::map<std::pair<int, std::string>, nlohmann::json> by_key(const std::string& path) {
  std::map<std::pair<int, std::string>, nlohmann::json> m;
  for (auto& j : read_jsonl(path)) m[{j["step"].get<int>(), j["agent"].get<std::string>()}] = j;
  return m;
}

// The fields of every (step, agent) perception line that must be equal between two
// runs of one seed; returns how many lines had a partner (0 makes equality weak).
inline int expect_same_perception(const std::string& expected_jsonl,
                                  const std::string& actual_jsonl) {
  const auto e = by_key(expected_jsonl);
  const auto d = by_key(actual_jsonl);
  EXPECT_GT(e.size(), 0u) << expected_jsonl;
  EXPECT_EQ(e.size(), d.size()) << actual_jsonl;
  int with_partner = 0;
  for (const auto& [key, line] : e) {
    auto it = d.find(key);
    if (it == d.end()) {
      ADD_FAILURE() << "missing step " << key.first << " " << key.second << " in " << actual_jsonl;
      continue;
    }
    for (const char* f : {"seg_iou", "boxes", "partners_used", "bytes_in", "bytes_out"})
      EXPECT_EQ(line[f], it->second[f]) << f << " at step " << key.first << " " << key.second;
    with_partner += line["partners_used"].empty() ? 0 : 1;
  }
  return with_partner;
}

}  // namespace coopsim::jobs::testing
