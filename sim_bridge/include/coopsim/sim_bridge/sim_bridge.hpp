#pragma once
// SimBridge: one SUMO run seen as a sequence of WorldStates, plus closed-loop control.
//
//   SimBridge bridge(load_scenario("scenarios/x/scenario.yaml"), SimBridgeOptions{});
//   while (...) { const WorldState& w = bridge.step(); bridge.set_cav_speed(id, v); }
//
// It starts SUMO (SumoProcess) or attaches to a running one, subscribes every vehicle
// at its departure to the variables a WorldState needs (one message per step with
// departures) and the simulation to departed/arrived/colliding ids, and picks CAVs
// with the manifest's CavSelection. Errors are fatal and thrown as coopsim::Error:
// SUMO refusing the config or exiting mid-run is reported with the tail of its log.
// A SUMO that ends the simulation itself (exit status 0) is not an error: ended().
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "coopsim/sim_bridge/cav_selection.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "coopsim/sim_bridge/world_state.hpp"

namespace coopsim::sim_bridge {

class TraciClient;
class SumoProcess;
struct StaticCache;  // private: world_state_decode.hpp

// All knobs of the bridge, defaults here. Unset optionals take the manifest's value.
struct SimBridgeOptions {
  std::string sumo_binary;            // empty: default_sumo_binary() (COOPSIM_SUMO or sumo)
  std::string traci_address;          // "host:port" attaches to a running SUMO instead
  std::optional<std::uint64_t> seed;  // SUMO --seed
  std::optional<double> step_length_s;
  std::optional<int> cav_count;  // overrides the manifest's selection with "first N"
  std::string log_path;          // SUMO's stdout/stderr; empty: a file in /tmp
  int client_order = 0;          // > 0: setOrder(client_order) for multi-client runs
  int num_clients = 1;           // SUMO --num-clients when we launch it
  bool closed_loop = false;      // hand CAVs to coopsim at first sight
  // Speed mode given to CAVs in closed loop: bits 1 and 2 keep SUMO's accel/decel
  // limits, the safe-speed and right-of-way checks (bits 0, 3, 4) are off, so only
  // coopsim's planner keeps the gap (and perception errors can cause collisions).
  int cav_speed_mode = 6;
  double connect_timeout_s = 30.0;
  // Type, length, width and height are the vehicle's vType's and fixed for its trip
  // (unless some client calls setType, which coopsim never does): read them once at
  // departure (gets in the departure message) instead of subscribing them every
  // step. SUMO's server pays per subscribed variable and vehicle each step (see
  // bench/sim_bridge); false subscribes all nine variables every step.
  bool static_attributes_once = true;
};

struct BridgeStats {
  std::int64_t vehicles_seen = 0, max_concurrent = 0, collisions = 0, cavs = 0;
  double traci_time_s = 0.0;
};

class SimBridge {
 public:
  SimBridge(const ScenarioManifest& manifest, const SimBridgeOptions& options);
  ~SimBridge();
  SimBridge(const SimBridge&) = delete;
  SimBridge& operator=(const SimBridge&) = delete;

  // Advances SUMO by one step and returns the new world (valid until the next step).
  const WorldState& step();
  const WorldState& world() const { return world_; }
  bool ended() const { return ended_; }

  // Commands a CAV's speed (m/s, >= 0); an unknown id or non-CAV is a coopsim::Error.
  void set_cav_speed(const std::string& id, double speed_mps);
  bool is_cav(const std::string& id) const { return cavs_.count(id) != 0; }
  const std::vector<Collision>& collisions() const { return world_.collisions; }

  BridgeStats stats() const;
  // Empty when attached to a running SUMO.
  const std::string& log_path() const { return log_path_; }
  int sumo_pid() const;  // -1 when attached
  const ScenarioManifest& manifest() const { return manifest_; }
  TraciClient& client() { return *client_; }

  // Closes TraCI and waits for SUMO to exit (killing it if it does not); idempotent.
  void close();

 private:
  void connect(const SimBridgeOptions& options);
  [[noreturn]] void fail_lost(const std::exception& cause);
  void read_collisions();

  ScenarioManifest manifest_;
  SimBridgeOptions options_;
  std::string log_path_, where_;
  std::unique_ptr<SumoProcess> process_;  // declared before client_: destroyed after it
  std::unique_ptr<TraciClient> client_;
  CavSelector selector_;
  std::unordered_set<std::string> cavs_;
  std::unique_ptr<StaticCache> statics_;
  WorldState world_;
  BridgeStats stats_;
  bool ended_ = false;
};

}  // namespace coopsim::sim_bridge
