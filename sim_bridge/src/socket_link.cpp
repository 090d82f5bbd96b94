#include "socket_link.hpp"

#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/traci_constants.hpp"
#include "coopsim/sim_bridge/traci_error.hpp"

namespace coopsim::sim_bridge {

using namespace traci;

namespace {

const std::vector<std::uint8_t>& simulation_vars() {
  static const std::vector<std::uint8_t> vars = {kVarTime, kVarDepartedVehicleIds,
                                                 kVarArrivedVehicleIds, kVarCollidingVehicleIds};
  return vars;
}

}  // namespace

SocketLink::SocketLink(const SocketLinkOptions& o) : options_(o) {
  if (o.traci_address.empty()) {
    where_ = o.launch.sumocfg_path;
    process_ = std::make_unique<SumoProcess>(o.launch);
    try {
      client_ = std::make_unique<TraciClient>("127.0.0.1", process_->port(), o.connect, [this] {
        process_->check_alive("before accepting TraCI");
      });
    } catch (const TraciError& e) {
      process_->wait_exit(0.5);
      process_->check_alive("while connecting (" + std::string(e.what()) + ")");
      throw Error(where_, std::string(e.what()) + "; SUMO log " + process_->log_path() + ": " +
                              process_->log_tail());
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
    client_ = std::make_unique<TraciClient>(o.traci_address.substr(0, colon), port, o.connect);
  }
  client_->subscribe_simulation(simulation_vars());
}

SocketLink::~SocketLink() {
  close();
}

void SocketLink::fail(const TraciError& cause) {
  if (process_) {
    process_->wait_exit(1.0);
    process_->check_alive("mid-run at step " + std::to_string(steps_done_ + 1) + " (" +
                          cause.what() + ")");
  }
  throw Error(where_,
              "TraCI failed at step " + std::to_string(steps_done_ + 1) + ": " + cause.what());
}

bool SocketLink::step(SumoStepRecord& out) {
  try {
    decode_step(client_->simulation_step(), out, statics_);
  } catch (const TraciError& e) {
    if (process_ && e.connection_lost()) {
      process_->wait_exit(1.0);
      if (process_->exited_cleanly()) return false;  // SUMO reached its end time
    }
    fail(e);
  }
  ++steps_done_;
  for (const auto& id : out.arrived) statics_.erase(id);
  return true;
}

void SocketLink::track(const std::vector<std::string>& ids, std::vector<SumoVehicleRecord>& out) {
  const bool once = options_.static_attributes_once;
  try {
    decode_vehicles(
        client_->subscribe_vehicles(ids, once ? dynamic_vehicle_vars() : all_vehicle_vars(),
                                    once ? static_vehicle_vars() : std::vector<std::uint8_t>{}),
        out, statics_);
  } catch (const TraciError& e) {
    fail(e);
  }
}

void SocketLink::set_speed(const std::string& id, double speed_mps) {
  try {
    client_->set_speed(id, speed_mps);
  } catch (const TraciError& e) {
    if (e.connection_lost()) fail(e);
    throw;
  }
}

void SocketLink::set_speed_mode(const std::string& id, int mode_bits) {
  try {
    client_->set_speed_mode(id, mode_bits);
  } catch (const TraciError& e) {
    fail(e);
  }
}

void SocketLink::collisions(std::vector<SumoCollisionRecord>& out) {
  try {
    decode_collisions(client_->get_simulation(kVarCollisions), out);
  } catch (const TraciError& e) {
    fail(e);
  }
}

void SocketLink::close() noexcept {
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
