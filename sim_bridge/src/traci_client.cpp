#include "coopsim/sim_bridge/traci_client.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include "coopsim/sim_bridge/traci_constants.hpp"
#include "coopsim/sim_bridge/traci_error.hpp"

namespace coopsim::sim_bridge {

using namespace traci;
using Clock = std::chrono::steady_clock;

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

int try_connect(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  const std::string service = std::to_string(port);
  if (getaddrinfo(host.c_str(), service.c_str(), &hints, &res) != 0 || res == nullptr) {
    throw TraciError("connect", "cannot resolve host '" + host + "'");
  }
  int fd = socket(res->ai_family, res->ai_socktype | SOCK_CLOEXEC, res->ai_protocol);
  if (fd >= 0 && ::connect(fd, res->ai_addr, res->ai_addrlen) != 0) {
    ::close(fd);
    fd = -1;
  }
  freeaddrinfo(res);
  return fd;
}

}  // namespace

TraciClient::TraciClient(const std::string& host, int port, const TraciConnectOptions& options,
                         const std::function<void()>& while_waiting) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(options.timeout_s);
  while ((fd_ = try_connect(host, port)) < 0) {
    if (Clock::now() > deadline) {
      throw TraciError("connect", "no TraCI server at " + host + ":" + std::to_string(port) +
                                      " after " + std::to_string(options.timeout_s) + " s");
    }
    if (while_waiting) while_waiting();
    std::this_thread::sleep_for(std::chrono::duration<double>(options.retry_interval_s));
  }
  // Each step is a small request/reply pair: Nagle would add up to 40 ms per step.
  const int one = 1;
  setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  if (options.order > 0) set_order(options.order);
  version_ = get_version();
  if (version_.api_version != kApiVersion) {
    const VersionInfo got = version_;
    close();
    throw TraciError("getVersion", "SUMO speaks TraCI API " + std::to_string(got.api_version) +
                                       " ('" + got.identifier + "'), coopsim needs API " +
                                       std::to_string(kApiVersion) + " (SUMO 1.15)");
  }
}

TraciClient::~TraciClient() {
  try {
    close();
  } catch (const std::exception&) {
    // Closing a dead connection: nothing left to tell SUMO.
  }
}

void TraciClient::send_all(const std::uint8_t* data, std::size_t size, const char* command) {
  while (size > 0) {
    const ssize_t n = ::send(fd_, data, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw TraciError(
          command, std::string("connection to SUMO lost while sending: ") + std::strerror(errno),
          true);
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

void TraciClient::recv_all(std::uint8_t* data, std::size_t size, const char* command) {
  while (size > 0) {
    const ssize_t n = ::recv(fd_, data, size, MSG_WAITALL);
    if (n < 0 && errno == EINTR) continue;
    if (n == 0) throw TraciError(command, "connection closed by SUMO", true);
    if (n < 0) {
      throw TraciError(command, std::string("connection to SUMO lost: ") + std::strerror(errno),
                       true);
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

TraciReader TraciClient::exchange(const char* command) {
  if (fd_ < 0) throw TraciError(command, "connection is closed");
  const auto& msg = writer_.finish();
  send_all(msg.data(), msg.size(), command);
  std::uint8_t header[4];
  recv_all(header, 4, command);
  const std::uint32_t total = (std::uint32_t{header[0]} << 24) | (std::uint32_t{header[1]} << 16) |
                              (std::uint32_t{header[2]} << 8) | std::uint32_t{header[3]};
  if (total < 4 || total > (1u << 30)) {
    throw TraciError(command, "reply length " + std::to_string(total) + " out of range");
  }
  reply_.resize(total - 4);
  recv_all(reply_.data(), reply_.size(), command);
  return TraciReader(reply_.data(), reply_.size(), command);
}

VersionInfo TraciClient::get_version() {
  ScopedTimer t(traci_time_s_);
  writer_.begin_message();
  writer_.begin_command(kCmdGetVersion);
  writer_.end_command();
  TraciReader r = exchange("getVersion");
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
  TraciReader r = exchange("setOrder");
  read_status(r, kCmdSetOrder);
}

const SubscriptionResults& TraciClient::simulation_step(double target_time_s) {
  ScopedTimer t(traci_time_s_);
  writer_.begin_message();
  writer_.begin_command(kCmdSimStep);
  writer_.f64(target_time_s);
  writer_.end_command();
  exchange("simulationStep");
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
  TraciReader r = exchange("vehicle.subscribe");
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
  TraciReader r = exchange("simulation.subscribe");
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
  TraciReader r = exchange("vehicle.setSpeed");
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
  TraciReader r = exchange("vehicle.setSpeedMode");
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
  TraciReader r = exchange("vehicle.slowDown");
  read_status(r, kCmdSetVehicleVariable);
}

VarValue TraciClient::get_vehicle(const std::string& id, std::uint8_t var) {
  ScopedTimer t(traci_time_s_);
  writer_.begin_message();
  writer_.begin_command(kCmdGetVehicleVariable);
  writer_.u8(var);
  writer_.string(id);
  writer_.end_command();
  TraciReader r = exchange("vehicle.get");
  return parse_get_reply(r, kCmdGetVehicleVariable, kResponseGetVehicleVariable, var);
}

VarValue TraciClient::get_simulation(std::uint8_t var) {
  ScopedTimer t(traci_time_s_);
  writer_.begin_message();
  writer_.begin_command(kCmdGetSimVariable);
  writer_.u8(var);
  writer_.string("");
  writer_.end_command();
  TraciReader r = exchange("simulation.get");
  return parse_get_reply(r, kCmdGetSimVariable, kResponseGetSimVariable, var);
}

void TraciClient::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  try {
    writer_.begin_message();
    writer_.begin_command(kCmdClose);
    writer_.end_command();
    TraciReader r = exchange("close");
    read_status(r, kCmdClose);
  } catch (...) {
    ::close(fd);
    fd_ = -1;
    throw;
  }
  ::close(fd);
  fd_ = -1;
}

}  // namespace coopsim::sim_bridge
