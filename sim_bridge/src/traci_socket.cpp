#include "traci_socket.hpp"

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "coopsim/sim_bridge/traci_error.hpp"

namespace coopsim::sim_bridge::detail {

namespace {

[[noreturn]] void lost(const char* command, const char* doing, int err) {
  throw TraciError(
      command, std::string("connection to SUMO lost while ") + doing + ": " + std::strerror(err),
      TraciFailure::kConnectionLost);
}

}  // namespace

WaitLimits limits_from_now(double timeout_s, const std::atomic<bool>* stop, double stop_grace_s) {
  WaitLimits l;
  l.deadline = SocketClock::now() + std::chrono::duration_cast<SocketClock::duration>(
                                        std::chrono::duration<double>(timeout_s));
  l.stop = stop;
  l.stop_grace = std::chrono::duration_cast<SocketClock::duration>(
      std::chrono::duration<double>(stop_grace_s));
  return l;
}

WaitOutcome wait_ready(int fd, short events, WaitLimits& limits) {
  while (true) {
    const auto now = SocketClock::now();
    if (limits.stop != nullptr && !limits.stopping && limits.stop->load()) {
      limits.stopping = true;
      limits.deadline = std::min(limits.deadline, now + limits.stop_grace);
    }
    if (now >= limits.deadline)
      return limits.stopping ? WaitOutcome::kStopped : WaitOutcome::kTimedOut;
    const auto left_ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(limits.deadline - now).count() + 1;
    pollfd p{fd, events, 0};
    const int r = ::poll(&p, 1, static_cast<int>(std::min<long long>(left_ms, kPollSliceMs)));
    // Ready, or an error or hang-up (POLLERR/POLLHUP) that the next send/recv reports.
    if (r > 0) return WaitOutcome::kDone;
  }
}

int connect_once(const std::string& host, int port, WaitLimits& limits, WaitOutcome& outcome) {
  outcome = WaitOutcome::kDone;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  const std::string service = std::to_string(port);
  if (getaddrinfo(host.c_str(), service.c_str(), &hints, &res) != 0 || res == nullptr)
    throw TraciError("connect", "cannot resolve host '" + host + "'");
  int fd =
      ::socket(res->ai_family, res->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, res->ai_protocol);
  if (fd >= 0 && ::connect(fd, res->ai_addr, res->ai_addrlen) != 0) {
    int err = errno;
    if (err == EINPROGRESS) {  // a remote host: the handshake is under way
      outcome = wait_ready(fd, POLLOUT, limits);
      socklen_t len = sizeof err;
      err = 0;
      if (outcome == WaitOutcome::kDone) ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
    }
    if (err != 0 || outcome != WaitOutcome::kDone) {
      ::close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(res);
  return fd;
}

WaitOutcome send_all(int fd, const std::uint8_t* data, std::size_t size, WaitLimits& limits,
                     const char* command) {
  while (size > 0) {
    const ssize_t n = ::send(fd, data, size, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      data += n;
      size -= static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) lost(command, "sending", errno);
    if (const WaitOutcome w = wait_ready(fd, POLLOUT, limits); w != WaitOutcome::kDone) return w;
  }
  return WaitOutcome::kDone;
}

WaitOutcome recv_all(int fd, std::uint8_t* data, std::size_t size, WaitLimits& limits,
                     const char* command) {
  while (size > 0) {
    const ssize_t n = ::recv(fd, data, size, MSG_DONTWAIT);
    if (n > 0) {
      data += n;
      size -= static_cast<std::size_t>(n);
      continue;
    }
    if (n == 0)
      throw TraciError(command, "connection closed by SUMO", TraciFailure::kConnectionLost);
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) lost(command, "receiving", errno);
    if (const WaitOutcome w = wait_ready(fd, POLLIN, limits); w != WaitOutcome::kDone) return w;
  }
  return WaitOutcome::kDone;
}

}  // namespace coopsim::sim_bridge::detail
