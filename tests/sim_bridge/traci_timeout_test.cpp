// Every wait of the TraCI client ends (traci_socket.hpp), against a server that never
// answers: a listening socket nobody reads (the kernel completes the handshake, so
// the client connects and then waits on its first reply), and a port nobody listens on.
// The reply timeout names the address and the command; a set stop flag ends the wait
// within the stop grace; the timeout option rejects what cannot work. No SUMO needed.
#include <gtest/gtest.h>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "coopsim/sim_bridge/sumo_connection.hpp"
#include "coopsim/sim_bridge/sumo_process.hpp"
#include "coopsim/sim_bridge/traci_client.hpp"
#include "coopsim/sim_bridge/traci_error.hpp"

namespace coopsim::sim_bridge {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// A TCP port on 127.0.0.1 that accepts connections and never sends a byte.
class SilentServer {
 public:
  SilentServer() {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof addr;
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
        ::listen(fd_, 4) != 0 || ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0)
      ADD_FAILURE() << "cannot listen on 127.0.0.1";
    port_ = ntohs(addr.sin_port);
  }
  ~SilentServer() { ::close(fd_); }
  int port() const { return port_; }

 private:
  int fd_ = -1;
  int port_ = 0;
};

TEST(TraciTimeout, SilentServerTimesOutNamingAddressAndCommand) {
  SilentServer server;
  TraciConnectOptions o;
  o.reply_timeout_s = 0.3;
  const auto t0 = Clock::now();
  try {
    TraciClient client("127.0.0.1", server.port(), o);
    FAIL() << "a server that never answers was accepted";
  } catch (const TraciError& e) {
    EXPECT_TRUE(e.timed_out());
    EXPECT_EQ(std::string(e.what()),
              "TraCI getVersion: SUMO at 127.0.0.1:" + std::to_string(server.port()) +
                  " did not answer command 0x00 (getVersion) within 0.3 s "
                  "(--sumo-timeout-s)");
  }
  const double took = seconds_since(t0);
  EXPECT_GE(took, 0.3);
  EXPECT_LT(took, 1.3) << "the deadline is one poll slice late at most, plus a loaded machine";
}

TEST(TraciTimeout, StopFlagEndsTheWaitWithinTheGrace) {
  SilentServer server;
  std::atomic<bool> stop{false};
  TraciConnectOptions o;
  o.reply_timeout_s = 30.0;
  o.stop = &stop;
  std::thread signal([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop.store(true);  // what the SIGTERM handler does
  });
  const auto t0 = Clock::now();
  try {
    TraciClient client("127.0.0.1", server.port(), o);
    ADD_FAILURE() << "a server that never answers was accepted";
  } catch (const Interrupted& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "stopped by a signal while waiting for SUMO at 127.0.0.1:" +
                  std::to_string(server.port()) + " to answer command 0x00 (getVersion)"),
              std::string::npos)
        << e.what();
  }
  signal.join();
  const double took = seconds_since(t0);
  EXPECT_GE(took, 0.2 + o.stop_grace_s);
  EXPECT_LT(took, 0.2 + o.stop_grace_s + 1.0) << "SIGTERM must end a stuck wait within 2 s";
}

TEST(TraciTimeout, NothingListeningTimesOutAndStopEndsTheRetries) {
  const int port = pick_free_port();
  TraciConnectOptions o;
  o.timeout_s = 0.3;
  auto t0 = Clock::now();
  try {
    TraciClient client("127.0.0.1", port, o);
    ADD_FAILURE() << "connected to a closed port";
  } catch (const TraciError& e) {
    EXPECT_EQ(std::string(e.what()), "TraCI connect: no TraCI server at 127.0.0.1:" +
                                         std::to_string(port) + " after 0.3 s");
  }
  EXPECT_LT(seconds_since(t0), 1.3);

  std::atomic<bool> stop{true};  // a signal came while SUMO was still starting
  o.timeout_s = 30.0;
  o.stop = &stop;
  t0 = Clock::now();
  EXPECT_THROW(TraciClient("127.0.0.1", port, o), Interrupted);
  EXPECT_LT(seconds_since(t0), 1.0);
}

TEST(TraciTimeout, TimeoutOptionRejectsWhatCannotWork) {
  for (double bad : {0.0, -1.0, std::nan(""), HUGE_VAL, 1e9}) {
    EXPECT_THROW(check_sumo_timeout(bad), UsageError) << bad;
  }
  EXPECT_NO_THROW(check_sumo_timeout(kDefaultSumoTimeoutS));
  EXPECT_NO_THROW(check_sumo_timeout(0.5));
  try {
    check_sumo_timeout(0.0);
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "--sumo-timeout-s: must be in (0, 86400] seconds");
  }
}

}  // namespace
}  // namespace coopsim::sim_bridge
