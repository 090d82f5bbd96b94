#include "coopsim/sim_bridge/sim_bridge.hpp"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>

#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/sumo_frames.hpp"
#include "coopsim/sim_bridge/sumo_process.hpp"
#include "coopsim/sim_bridge/traci_client.hpp"
#include "coopsim/sim_bridge/traci_constants.hpp"
#include "coopsim/sim_bridge/traci_error.hpp"
#include "world_state_decode.hpp"

namespace coopsim::sim_bridge {

using namespace traci;

namespace {

const std::vector<std::uint8_t>& simulation_vars() {
  static const std::vector<std::uint8_t> vars = {kVarTime, kVarDepartedVehicleIds,
                                                 kVarArrivedVehicleIds, kVarCollidingVehicleIds};
  return vars;
}

std::string temp_log_path() {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path();
  return (dir /
          ("coopsim-sumo-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".log"))
      .string();
}

}  // namespace

SimBridge::SimBridge(const ScenarioManifest& manifest, const SimBridgeOptions& options)
    : manifest_(manifest),
      options_(options),
      selector_(manifest.cavs),
      statics_(std::make_unique<StaticCache>()) {
  if (options.cav_count) {
    if (*options.cav_count < 0) throw UsageError("--cavs", "must be >= 0");
    CavSelection sel;
    sel.mode = CavMode::kCount;
    sel.count = *options.cav_count;
    selector_ = CavSelector(sel);
  }
  connect(options);
}

SimBridge::~SimBridge() {
  close();
}

void SimBridge::connect(const SimBridgeOptions& o) {
  TraciConnectOptions copts;
  copts.timeout_s = o.connect_timeout_s;
  copts.order = o.client_order;
  if (o.traci_address.empty()) {
    SumoLaunchOptions launch;
    launch.sumo_binary = o.sumo_binary.empty() ? default_sumo_binary() : o.sumo_binary;
    launch.sumocfg_path = manifest_.sumocfg_path;
    launch.seed = o.seed.value_or(manifest_.seed);
    launch.step_length_s = o.step_length_s.value_or(manifest_.step_length_s);
    if (!(launch.step_length_s > 0.0)) throw UsageError("--step-length", "must be > 0");
    launch.num_clients = o.num_clients;
    log_path_ = o.log_path.empty() ? temp_log_path() : o.log_path;
    launch.log_path = log_path_;
    where_ = manifest_.sumocfg_path;
    process_ = std::make_unique<SumoProcess>(launch);
    try {
      client_ = std::make_unique<TraciClient>("127.0.0.1", process_->port(), copts, [this] {
        process_->check_alive("before accepting TraCI");
      });
    } catch (const TraciError& e) {
      process_->wait_exit(0.5);
      process_->check_alive("while connecting (" + std::string(e.what()) + ")");
      throw Error(where_,
                  std::string(e.what()) + "; SUMO log " + log_path_ + ": " + process_->log_tail());
    }
  } else {
    where_ = "--traci " + o.traci_address;
    const auto colon = o.traci_address.rfind(':');
    int port = 0;
    try {
      port = colon == std::string::npos ? 0 : std::stoi(o.traci_address.substr(colon + 1));
    } catch (const std::exception&) {
      port = 0;
    }
    if (port <= 0 || port > 65535) throw UsageError(where_, "expected HOST:PORT");
    client_ = std::make_unique<TraciClient>(o.traci_address.substr(0, colon), port, copts);
  }
  client_->subscribe_simulation(simulation_vars());
}

void SimBridge::fail_lost(const std::exception& cause) {
  if (process_) {
    process_->wait_exit(1.0);
    process_->check_alive("mid-run at step " + std::to_string(world_.step + 1) + " (" +
                          cause.what() + ")");
  }
  throw Error(where_,
              "TraCI failed at step " + std::to_string(world_.step + 1) + ": " + cause.what());
}

const WorldState& SimBridge::step() {
  if (ended_) return world_;
  try {
    const SubscriptionResults& res = client_->simulation_step();
    world_.vehicles.clear();
    world_.collisions.clear();
    decode_step(res, world_, cavs_, *statics_);
    ++world_.step;
    if (!world_.departed.empty()) {
      std::vector<std::string> new_cavs;
      for (const auto& id : world_.departed) {
        if (selector_.on_departure(id)) {
          cavs_.insert(id);
          new_cavs.push_back(id);
        }
      }
      const bool once = options_.static_attributes_once;
      decode_vehicles(client_->subscribe_vehicles(
                          world_.departed, once ? dynamic_vehicle_vars() : all_vehicle_vars(),
                          once ? static_vehicle_vars() : std::vector<std::uint8_t>{}),
                      world_, cavs_, *statics_);
      if (options_.closed_loop) {
        for (const auto& id : new_cavs) client_->set_speed_mode(id, options_.cav_speed_mode);
      }
    }
    for (const auto& id : world_.arrived) {
      cavs_.erase(id);
      statics_->erase(id);
    }
    if (!world_.colliding.empty()) read_collisions();
  } catch (const TraciError& e) {
    if (process_ && e.connection_lost()) {
      process_->wait_exit(1.0);
      if (process_->exited_cleanly()) {
        ended_ = true;  // SUMO reached its end time or ran out of vehicles
        return world_;
      }
    }
    fail_lost(e);
  }
  stats_.vehicles_seen += static_cast<std::int64_t>(world_.departed.size());
  stats_.max_concurrent = std::max<std::int64_t>(stats_.max_concurrent,
                                                 static_cast<std::int64_t>(world_.vehicles.size()));
  stats_.collisions += static_cast<std::int64_t>(world_.collisions.size());
  return world_;
}

void SimBridge::read_collisions() {
  const VarValue v = client_->get_simulation(kVarCollisions);
  decode_collisions(v, world_.collisions);
}

void SimBridge::set_cav_speed(const std::string& id, double speed_mps) {
  if (!is_cav(id)) throw Error("set_cav_speed", "'" + id + "' is not a CAV in the simulation");
  if (!std::isfinite(speed_mps) || speed_mps < 0.0) {
    throw Error("set_cav_speed", "speed for '" + id + "' must be finite and >= 0");
  }
  try {
    client_->set_speed(id, speed_mps);
  } catch (const TraciError& e) {
    if (e.connection_lost()) fail_lost(e);
    throw;
  }
}

BridgeStats SimBridge::stats() const {
  BridgeStats s = stats_;
  s.cavs = selector_.selected();
  s.traci_time_s = client_ ? client_->traci_time_s() : 0.0;
  return s;
}

int SimBridge::sumo_pid() const {
  return process_ ? static_cast<int>(process_->pid()) : -1;
}

void SimBridge::close() {
  if (client_) {
    try {
      client_->close();
    } catch (const std::exception&) {
      // SUMO already gone: nothing to tell it.
    }
  }
  if (process_) {
    process_->wait_exit(2.0);  // SUMO exits by itself after close
    process_->stop();
  }
}

}  // namespace coopsim::sim_bridge
