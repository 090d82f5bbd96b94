#pragma once
// `coopsim bridge` without --domain: SUMO headless (in-process by default, or a child
// or a running SUMO over TraCI) stepped through the bridge alone, with an optional
// FCD-like trace. It lives in sim_bridge, not jobs/, because it needs nothing but the
// bridge: `coopsim bridge` then runs without loading libtorch (apps/README.md).
//
// Results are written as they come: the trace is flushed per step, SUMO's log goes to
// <out>/sumo.log, and <out>/summary.json is written on every exit path that has a
// bridge, `stop` (SIGINT/SIGTERM) and SUMO dying mid-run included (the summary records
// the error, then the function throws coopsim::Error).
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "coopsim/sim_bridge/sumo_connection.hpp"

namespace coopsim::sim_bridge {

struct BridgeOnlyConfig {
  std::string scenario;  // manifest (.yaml) or .sumocfg
  std::optional<int> steps, cavs;
  std::optional<double> cav_rate;
  std::optional<std::uint64_t> seed;
  std::optional<double> step_length_s;
  std::string trace;         // .csv or .jsonl; empty: none
  SumoConnection sumo;       // libsumo by default; see sumo_connection.hpp
  std::string out_dir;       // empty: no files besides the trace
  int client_order = 0;      // TraCI setOrder for multi-client runs
  bool closed_loop = false;  // hand the CAVs to coopsim (setSpeedMode)
  bool subscribe_static = false;
  bool progress = true;
};

// Returns the summary (also written to out_dir/summary.json when out_dir is set).
nlohmann::json run_bridge_only(const BridgeOnlyConfig& config,
                               const std::atomic<bool>* stop = nullptr);

}  // namespace coopsim::sim_bridge
