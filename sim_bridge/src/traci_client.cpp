#include "coopsim/sim_bridge/traci_client.hpp"

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "coopsim/sim_bridge/traci_constants.hpp"
#include "coopsim/sim_bridge/traci_error.hpp"
#include "traci_socket.hpp"

namespace coopsim::sim_bridge {

using namespace traci;
using Clock = std::chrono::steady_clock;
using detail::WaitOutcome;

namespace {

// Adds wall time to a counter on every exit path.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& total) : total_(total), start_(Clock::now()) {}
  ~ScopedTimer() { total_ += std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  double& total_;
  Clock::time_point start_;
};

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

// "0x02 (simulationStep)": the id SUMO's own messages and TraCIConstants.h use.
std::string command_label(std::uint8_t id, const char* command) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", static_cast<unsigned>(id));
  return std::string(buf) + " (" + command + ")";
}

}  // namespace

TraciClient::TraciClient(const std::string& host, int port, const TraciConnectOptions& options,
                         const std::function<void()>& while_waiting)
    : address_(host + ":" + std::to_string(port)),
      reply_timeout_s_(options.reply_timeout_s),
      stop_grace_s_(options.stop_grace_s),
      stop_(options.stop) {
  connect(host, port, options, while_waiting);
  // Each step is a small request/reply pair: Nagle would add up to 40 ms per step.
  const int one = 1;
  setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  try {
    if (options.order > 0) set_order(options.order);
    version_ = get_version();
  } catch (...) {
    drop();  // no destructor runs for a constructor that throws
    throw;
  }
  if (version_.api_version != kApiVersion) {
    const VersionInfo got = version_;
    close();
    throw TraciError("getVersion", "SUMO speaks TraCI API " + std::to_string(got.api_version) +
                                       " ('" + got.identifier + "'), coopsim needs API " +
                                       std::to_string(kApiVersion) + " (SUMO 1.15)");
  }
}

void TraciClient::connect(const std::string& host, int port, const TraciConnectOptions& options,
                          const std::function<void()>& while_waiting) {
  // One deadline for all attempts; no grace after a stop: nothing is under way yet.
  detail::WaitLimits limits = detail::limits_from_now(options.timeout_s, options.stop, 0.0);
  while (true) {
    WaitOutcome outcome = WaitOutcome::kDone;
    fd_ = detail::connect_once(host, port, limits, outcome);
    if (fd_ >= 0) return;
    if (outcome == WaitOutcome::kDone) {  // refused: SUMO has not opened its port yet
      if (while_waiting) while_waiting();
      std::this_thread::sleep_for(std::chrono::duration<double>(options.retry_interval_s));
      if (options.stop != nullptr && options.stop->load()) outcome = WaitOutcome::kStopped;
      if (Clock::now() >= limits.deadline) outcome = WaitOutcome::kTimedOut;
    }
    if (outcome == WaitOutcome::kStopped)
      throw Interrupted("TraCI connect",
                        "stopped by a signal while connecting to SUMO at " + address_);
    if (outcome == WaitOutcome::kTimedOut)
      throw TraciError("connect",
                       "no TraCI server at " + address_ + " after " + seconds(options.timeout_s));
  }
}

TraciClient::~TraciClient() {
  try {
    close();
  } catch (const std::exception&) {
    // Closing a dead connection: nothing left to tell SUMO.
  }
}

void TraciClient::drop() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

TraciReader TraciClient::exchange(const char* command, std::uint8_t id) {
  if (fd_ < 0) throw TraciError(command, "connection is closed");
  detail::WaitLimits limits = detail::limits_from_now(reply_timeout_s_, stop_, stop_grace_s_);
  const auto& msg = writer_.finish();
  const auto check = [&](WaitOutcome w, const char* verb) {
    if (w == WaitOutcome::kDone) return;
    drop();
    const std::string what = command_label(id, command);
    if (w == WaitOutcome::kStopped)
      throw Interrupted("TraCI " + std::string(command),
                        "stopped by a signal while waiting for SUMO at " + address_ + " to " +
                            verb + " command " + what);
    throw TraciError(command,
                     "SUMO at " + address_ + " did not " + verb + " command " + what + " within " +
                         seconds(reply_timeout_s_) + " (--sumo-timeout-s)",
                     TraciFailure::kTimedOut);
  };
  check(detail::send_all(fd_, msg.data(), msg.size(), limits, command), "take");
  std::uint8_t header[4];
  check(detail::recv_all(fd_, header, 4, limits, command), "answer");
  const std::uint32_t total = (std::uint32_t{header[0]} << 24) | (std::uint32_t{header[1]} << 16) |
                              (std::uint32_t{header[2]} << 8) | std::uint32_t{header[3]};
  if (total < 4 || total > (1u << 30)) {
    throw TraciError(command, "reply length " + std::to_string(total) + " out of range");
  }
  reply_.resize(total - 4);
  check(detail::recv_all(fd_, reply_.data(), reply_.size(), limits, command), "answer");
  return TraciReader(reply_.data(), reply_.size(), command);
}

VersionInfo TraciClient::get_version() {
  ScopedTimer t(traci_time_s_);
  writer_.begin_message();
  writer_.begin_command(kCmdGetVersion);
  writer_.end_command();
  TraciReader r = exchange("getVersion", kCmdGetVersion);
  VersionInfo v = parse_version_reply(r);
  if (!r.at_end()) r.fail("bytes after the version response");
  return v;
}

void TraciClient::set_order(int order) {
  ScopedTimer t(traci_time_s_);
  writer_.begin_message();
  writer_.begin_command(kCmdSetOrder);
  writer_.i32(order);
  writer_.end_command();
  TraciReader r = exchange("setOrder", kCmdSetOrder);
  read_status(r, kCmdSetOrder);
}

const SubscriptionResults& TraciClient::simulation_step(double target_time_s) {
  ScopedTimer t(traci_time_s_);
  writer_.begin_message();
  writer_.begin_command(kCmdSimStep);
  writer_.f64(target_time_s);
  writer_.end_command();
  exchange("simulationStep", kCmdSimStep);
  results_.clear();
  parse_step_reply(reply_.data(), reply_.size(), results_);
  return results_;
}

const SubscriptionResults& TraciClient::subscribe_vehicles(
    const std::vector<std::string>& ids, const std::vector<std::uint8_t>& vars,
    const std::vector<std::uint8_t>& get_vars) {
  ScopedTimer t(traci_time_s_);
  results_.clear();
  if (ids.empty()) return results_;
  writer_.begin_message();
  for (const auto& id : ids) {
    for (std::uint8_t v : get_vars) {
      writer_.begin_command(kCmdGetVehicleVariable);
      writer_.u8(v);
      writer_.string(id);
      writer_.end_command();
    }
    writer_.begin_command(kCmdSubscribeVehicleVariable);
    writer_.f64(kSubscribeBeginAlways);
    writer_.f64(kSubscribeEndAlways);
    writer_.string(id);
    writer_.u8(static_cast<std::uint8_t>(vars.size()));
    for (std::uint8_t v : vars) writer_.u8(v);
    writer_.end_command();
  }
  TraciReader r = exchange("vehicle.subscribe", kCmdSubscribeVehicleVariable);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    for (std::uint8_t v : get_vars) {
      SubscriptionResult obj;
      obj.response_id = kResponseGetVehicleVariable;
      obj.first_var = results_.vars.size();
      obj.var_count = 1;
      results_.vars.push_back(parse_get_reply(r, kCmdGetVehicleVariable,
                                              kResponseGetVehicleVariable, v, &obj.object_id));
      results_.objects.push_back(obj);
    }
    read_status(r, kCmdSubscribeVehicleVariable);
    read_subscription_response(r, results_);
  }
  if (!r.at_end()) r.fail("bytes after the last subscription response");
  return results_;
}

const SubscriptionResults& TraciClient::subscribe_simulation(
    const std::vector<std::uint8_t>& vars) {
  ScopedTimer t(traci_time_s_);
  writer_.begin_message();
  writer_.begin_command(kCmdSubscribeSimVariable);
  writer_.f64(kSubscribeBeginAlways);
  writer_.f64(kSubscribeEndAlways);
  writer_.string("");
  writer_.u8(static_cast<std::uint8_t>(vars.size()));
  for (std::uint8_t v : vars) writer_.u8(v);
  writer_.end_command();
  TraciReader r = exchange("simulation.subscribe", kCmdSubscribeSimVariable);
  results_.clear();
  read_status(r, kCmdSubscribeSimVariable);
  read_subscription_response(r, results_);
  if (!r.at_end()) r.fail("bytes after the subscription response");
  return results_;
}

void TraciClient::set_speed(const std::string& id, double speed_mps) {
  ScopedTimer t(traci_time_s_);
  writer_.begin_message();
  writer_.begin_command(kCmdSetVehicleVariable);
  writer_.u8(kVarSpeed);
  writer_.string(id);
  writer_.u8(kTypeDouble);
  writer_.f64(speed_mps);
  writer_.end_command();
  TraciReader r = exchange("vehicle.setSpeed", kCmdSetVehicleVariable);
  read_status(r, kCmdSetVehicleVariable);
}

void TraciClient::set_speed_mode(const std::string& id, int mode_bits) {
  ScopedTimer t(traci_time_s_);
  writer_.begin_message();
  writer_.begin_command(kCmdSetVehicleVariable);
  writer_.u8(kVarSpeedMode);
  writer_.string(id);
  writer_.u8(kTypeInteger);
  writer_.i32(mode_bits);
  writer_.end_command();
  TraciReader r = exchange("vehicle.setSpeedMode", kCmdSetVehicleVariable);
  read_status(r, kCmdSetVehicleVariable);
}

void TraciClient::slow_down(const std::string& id, double speed_mps, double duration_s) {
  ScopedTimer t(traci_time_s_);
  writer_.begin_message();
  writer_.begin_command(kCmdSetVehicleVariable);
  writer_.u8(kCmdSlowDown);
  writer_.string(id);
  writer_.u8(kTypeCompound);
  writer_.i32(2);
  writer_.u8(kTypeDouble);
  writer_.f64(speed_mps);
  writer_.u8(kTypeDouble);
  writer_.f64(duration_s);
  writer_.end_command();
  TraciReader r = exchange("vehicle.slowDown", kCmdSetVehicleVariable);
  read_status(r, kCmdSetVehicleVariable);
}

VarValue TraciClient::get_vehicle(const std::string& id, std::uint8_t var) {
  ScopedTimer t(traci_time_s_);
  writer_.begin_message();
  writer_.begin_command(kCmdGetVehicleVariable);
  writer_.u8(var);
  writer_.string(id);
  writer_.end_command();
  TraciReader r = exchange("vehicle.get", kCmdGetVehicleVariable);
  return parse_get_reply(r, kCmdGetVehicleVariable, kResponseGetVehicleVariable, var);
}

VarValue TraciClient::get_simulation(std::uint8_t var) {
  ScopedTimer t(traci_time_s_);
  writer_.begin_message();
  writer_.begin_command(kCmdGetSimVariable);
  writer_.u8(var);
  writer_.string("");
  writer_.end_command();
  TraciReader r = exchange("simulation.get", kCmdGetSimVariable);
  return parse_get_reply(r, kCmdGetSimVariable, kResponseGetSimVariable, var);
}

void TraciClient::close() {
  if (fd_ < 0) return;
  try {
    writer_.begin_message();
    writer_.begin_command(kCmdClose);
    writer_.end_command();
    TraciReader r = exchange("close", kCmdClose);
    read_status(r, kCmdClose);
  } catch (...) {
    drop();  // exchange may have dropped it already: drop() closes the fd once
    throw;
  }
  drop();
}

}  // namespace coopsim::sim_bridge
