#pragma once
// SimBridge: one SUMO run seen as a sequence of WorldStates, plus closed-loop control.
//
//   SimBridge bridge(load_scenario("scenarios/x/scenario.yaml"), SimBridgeOptions{});
//   while (...) { const WorldState& w = bridge.step(); bridge.set_cav_speed(id, v); }
//
// Two transports carry SUMO (SimBridgeOptions::transport, sumo_connection.hpp):
// libsumo in this process (default) or a socket to a `sumo` child or a running SUMO.
// Both give the same WorldStates for the same scenario and seed. The bridge tracks
// every vehicle from its departure (the socket transport subscribes it: one message
// per step), picks CAVs with the manifest's CavSelection, and converts SUMO's poses
// to coopsim's frame. Errors are fatal and thrown as coopsim::Error: SUMO refusing
// the config or failing mid-run is reported with the tail of its log. A SUMO that
// exits cleanly under the socket client is not an error: ended(). (SUMO's end time
// does not end a simulation a client drives: callers decide how many steps to run.)
// Socket only: a SUMO that does not answer within sumo_timeout_s is an Error too (the
// child is killed), and a set `stop` flag ends a wait with coopsim::Interrupted.
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "coopsim/sim_bridge/cav_selection.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "coopsim/sim_bridge/sumo_connection.hpp"
#include "coopsim/sim_bridge/world_state.hpp"

namespace coopsim::sim_bridge {

class TraciClient;
class SumoLink;  // private: sumo_link.hpp
struct SumoVehicleRecord;
struct SumoStepRecord;

// All knobs of the bridge, defaults here. Unset optionals take the manifest's value.
struct SimBridgeOptions {
  // libsumo unless one of the socket-only settings below asks for a SUMO process.
  SumoTransport transport = SumoTransport::kLibsumo;
  // Socket only (setting one selects the socket transport):
  std::string sumo_binary;    // the sumo child to launch; empty: default_sumo_binary()
  std::string traci_address;  // "host:port" attaches to a running SUMO instead
  // Both transports:
  std::optional<std::uint64_t> seed;  // SUMO --seed
  std::optional<double> step_length_s;
  std::optional<int> cav_count;    // overrides the manifest's selection with "first N"
  std::optional<double> cav_rate;  // overrides it with a penetration rate in (0, 1]
  std::string log_path;            // SUMO's stdout/stderr; empty: a file in /tmp
  int client_order = 0;            // socket: > 0: setOrder(client_order), multi-client runs
  int num_clients = 1;             // socket: SUMO --num-clients when we launch it
  bool closed_loop = false;        // hand CAVs to coopsim at first sight
  // Speed mode given to CAVs in closed loop: bits 1 and 2 keep SUMO's accel/decel
  // limits, the safe-speed and right-of-way checks (bits 0, 3, 4) are off, so only
  // coopsim's planner keeps the gap (and perception errors can cause collisions).
  int cav_speed_mode = 6;
  // Socket: the longest wait on SUMO (connecting, each reply; sumo_connection.hpp;
  // unset: kDefaultSumoTimeoutS, set with libsumo: a UsageError), and a flag that gives
  // up any wait when set (SIGINT/SIGTERM), throwing coopsim::Interrupted
  // (common/interrupted.hpp) within ~0.3 s.
  std::optional<double> sumo_timeout_s;
  const std::atomic<bool>* stop = nullptr;
  // Type, length, width and height are the vehicle's vType's and fixed for its trip
  // (unless some client calls setType, which coopsim never does): read them once at
  // departure (gets in the departure message) instead of subscribing them every
  // step. SUMO's server pays per subscribed variable and vehicle each step (see
  // bench/sim_bridge); false subscribes all nine variables every step.
  bool static_attributes_once = true;

  void set_connection(const SumoConnection& c) {
    transport = c.transport;
    sumo_binary = c.sumo_binary;
    traci_address = c.traci_address;
    sumo_timeout_s = c.timeout_s;
  }
};

struct BridgeStats {
  std::int64_t vehicles_seen = 0, max_concurrent = 0, collisions = 0, cavs = 0;
  double traci_time_s = 0.0;  // wall time inside SUMO calls (either transport)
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
  int sumo_pid() const;  // the sumo child's; -1 when attached or in-process
  SumoTransport transport() const { return transport_; }
  const ScenarioManifest& manifest() const { return manifest_; }
  // The socket transport's TraCI client (for gets no WorldState carries); throws
  // coopsim::Error on the libsumo transport.
  TraciClient& client();

  // Closes TraCI and waits for SUMO to exit (killing it if it does not); idempotent.
  void close();

 private:
  void connect(const SimBridgeOptions& options);
  // Runs one link call; a failure that is not already a coopsim::Error (libsumo's)
  // becomes one naming the scenario and the step.
  template <class F>
  void guarded(const char* what, F&& f);
  void append_vehicles(std::vector<SumoVehicleRecord>& records);
  void pick_group();  // CavMode::kNearest

  ScenarioManifest manifest_;
  SimBridgeOptions options_;
  SumoTransport transport_ = SumoTransport::kLibsumo;
  std::string log_path_, where_;
  std::unique_ptr<SumoLink> link_;
  std::unique_ptr<SumoStepRecord> record_;  // reused step after step
  CavSelector selector_;
  std::unordered_set<std::string> cavs_;
  WorldState world_;
  BridgeStats stats_;
  bool ended_ = false;
};

}  // namespace coopsim::sim_bridge
