#pragma once
// Our own TraCI client (TCP, API version 20 / SUMO 1.15).
//
// One instance owns one connection. Every call sends one message and reads one
// reply message; replies are parsed in place (see traci_reply.hpp), so views
// returned by a call are valid until the next call. Every failure is a TraciError
// (fatal for the run): SUMO's error status, broken framing, the connection lost, or
// SUMO not answering within reply_timeout_s.
//
// No wait is unbounded (traci_socket.hpp): connecting, each send and each reply have a
// deadline, and a set `stop` flag (SIGINT/SIGTERM) ends any wait within stop_grace_s
// plus a poll slice, throwing coopsim::Interrupted. After a timeout or an interruption
// the connection is dropped without the close command (a half-read reply leaves the
// stream unusable), so close() and the destructor never wait on such a SUMO again.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "coopsim/sim_bridge/traci_reply.hpp"
#include "coopsim/sim_bridge/traci_storage.hpp"

namespace coopsim::sim_bridge {

struct TraciConnectOptions {
  double timeout_s = 30.0;         // give up connecting after this long
  double retry_interval_s = 0.05;  // SUMO opens its port a moment after it starts
  double reply_timeout_s = 30.0;   // each command: sending it and SUMO's whole reply
  // Set (by a signal handler) to give up any wait; null: only the deadlines.
  const std::atomic<bool>* stop = nullptr;
  // After `stop`, a reply already under way may still come: a healthy SUMO answers a step in
  // milliseconds, and what is left of the 2 s a stop may take goes to writing the summary.
  double stop_grace_s = 0.25;
  // > 0: setOrder(order) as the first command, as SUMO wants in multi-client runs
  // (--num-clients > 1: clients are served in ascending order each step).
  int order = 0;
};

class TraciClient {
 public:
  // Connects with retry and TCP_NODELAY, sends setOrder when asked, then checks the API version (a
  // different version is refused with a TraciError naming both). `while_waiting` runs between
  // attempts and may throw (the launcher checks that SUMO is still alive there). A set stop
  // flag throws coopsim::Interrupted.
  TraciClient(const std::string& host, int port, const TraciConnectOptions& options = {},
              const std::function<void()>& while_waiting = {});
  ~TraciClient();
  TraciClient(const TraciClient&) = delete;
  TraciClient& operator=(const TraciClient&) = delete;

  const traci::VersionInfo& version() const { return version_; }
  traci::VersionInfo get_version();
  void set_order(int order);

  // One simulation step; returns this step's subscription results.
  const traci::SubscriptionResults& simulation_step(double target_time_s = 0.0);

  // Subscribes each vehicle to `vars` for the whole run and reads `get_vars` once,
  // all in one message. The result holds, per vehicle, one object per get
  // (response kResponseGetVehicleVariable, one variable) and then the subscription's
  // current values (SUMO answers a subscribe with them).
  const traci::SubscriptionResults& subscribe_vehicles(
      const std::vector<std::string>& ids, const std::vector<std::uint8_t>& vars,
      const std::vector<std::uint8_t>& get_vars = {});
  const traci::SubscriptionResults& subscribe_simulation(const std::vector<std::uint8_t>& vars);

  // Vehicle control.
  void set_speed(const std::string& id, double speed_mps);  // < 0 gives control back
  void set_speed_mode(const std::string& id, int mode_bits);
  void slow_down(const std::string& id, double speed_mps, double duration_s);

  // Per-vehicle gets, for what no subscription covers (and for tests).
  traci::VarValue get_vehicle(const std::string& id, std::uint8_t var);
  traci::VarValue get_simulation(std::uint8_t var);

  // Sends close and shuts the socket; safe to call twice. The destructor closes
  // without waiting for a reply when the connection is already lost.
  void close();
  bool is_open() const { return fd_ >= 0; }
  const std::string& address() const { return address_; }  // "host:port"

  // Wall time spent inside TraCI calls (send + wait + parse), for the summary.
  double traci_time_s() const { return traci_time_s_; }

 private:
  // Sends writer_'s message (its first command `id`, named `command`) and reads the
  // reply message into reply_, within the reply timeout.
  traci::TraciReader exchange(const char* command, std::uint8_t id);
  void connect(const std::string& host, int port, const TraciConnectOptions& options,
               const std::function<void()>& while_waiting);
  // The connection is unusable (timed out, interrupted): close it without the close command.
  void drop();

  int fd_ = -1;
  std::string address_;
  double reply_timeout_s_ = 30.0, stop_grace_s_ = 0.25;
  const std::atomic<bool>* stop_ = nullptr;
  traci::TraciWriter writer_;
  std::vector<std::uint8_t> reply_;
  traci::SubscriptionResults results_;
  traci::VersionInfo version_;
  double traci_time_s_ = 0.0;
};

}  // namespace coopsim::sim_bridge
