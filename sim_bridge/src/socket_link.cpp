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
    } catch (const Interrupted&) {
      process_->kill_now();  // a SIGTERM'd SUMO still loading may take seconds to notice
      throw;
    } catch (const TraciError& e) {
      if (!e.timed_out()) {  // SUMO may have died: say so, with its exit status
        process_->wait_exit(0.5);
        process_->check_alive("while connecting (" + std::string(e.what()) + ")");
      }
      process_->kill_now();  // alive but not serving TraCI in time: nothing to wait for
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

void SocketLink::fail(const TraciError& cause, bool stepping) {
  // A step that failed is the next one; any other command acts on the step just made.
  const std::string at = "at step " + std::to_string(steps_done_ + (stepping ? 1 : 0));
  if (process_ && cause.timed_out()) {
    // A SUMO that stopped answering cannot be asked to exit: kill it now, so the run
    // ends with no process left behind and SUMO's log complete.
    const std::string state = process_->state_word();
    process_->kill_now();
    throw Error(where_, "TraCI failed " + at + ": " + cause.what() + "; sumo (pid " +
                            std::to_string(process_->pid()) + ", " + state +
                            ") killed; last lines of " + process_->log_path() + ": " +
                            process_->log_tail());
  }
  if (process_) {
    process_->wait_exit(1.0);
    process_->check_alive("mid-run " + at + " (" + cause.what() + ")");
  }
  throw Error(where_, "TraCI failed " + at + ": " + cause.what());
}

bool SocketLink::step(SumoStepRecord& out) {
  try {
    decode_step(client_->simulation_step(), out, statics_);
  } catch (const TraciError& e) {
    if (process_ && e.connection_lost()) {
      process_->wait_exit(1.0);
      if (process_->exited_cleanly()) return false;  // SUMO reached its end time
    }
    fail(e, true);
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
    if (e.connection_lost() || e.timed_out()) fail(e);
    throw;  // SUMO's error status (an unknown vehicle): the connection is still usable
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
  bool said_goodbye = false;
  if (client_ && client_->is_open()) {
    try {
      client_->close();
      said_goodbye = true;
    } catch (const std::exception&) {
      // SUMO gone, not answering, or a stop signal cut the wait short.
    }
  }
  if (process_) {
    if (said_goodbye) {
      process_->wait_exit(2.0);  // SUMO exits by itself after close
      process_->stop();
    } else {
      process_->kill_now();  // it never heard close (or is gone): no grace to wait out
    }
  }
}

}  // namespace coopsim::sim_bridge
