#pragma once
// Private: the TraCI client's TCP socket, where every wait on SUMO ends.
//
// Why: a SUMO that stops answering (SIGSTOP, a hung or swapping host, a network
// partition) left a blocking recv() waiting forever, and SIGTERM with it: recv restarts
// after EINTR, and the signal may be delivered to any other thread of the run anyway.
// Here the socket is non-blocking and every wait is a poll() of at most kPollSliceMs,
// so a deadline ends it and the caller's stop flag (set by SIGINT/SIGTERM) is seen
// within a slice, whichever thread took the signal.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

namespace coopsim::sim_bridge::detail {

using SocketClock = std::chrono::steady_clock;

inline constexpr int kPollSliceMs = 50;

enum class WaitOutcome { kDone, kTimedOut, kStopped };

// The limits of one exchange. Once the stop flag is seen the deadline is pulled in to
// `stop_grace` from then: a healthy SUMO's reply already on its way is still read (the
// step completes and the connection closes politely), a stuck one is given up quickly.
struct WaitLimits {
  SocketClock::time_point deadline;
  const std::atomic<bool>* stop = nullptr;  // null: only the deadline
  SocketClock::duration stop_grace{};
  bool stopping = false;  // the stop flag was seen (set by wait_ready)
};

WaitLimits limits_from_now(double timeout_s, const std::atomic<bool>* stop, double stop_grace_s);

// Waits until `fd` is ready for `events` (POLLIN or POLLOUT, or has an error the next
// call reports), or the limits end.
WaitOutcome wait_ready(int fd, short events, WaitLimits& limits);

// One connection attempt to host:port (IPv4) within the limits. Returns a connected,
// non-blocking fd, or -1 with `outcome` kDone when refused or unreachable (try again)
// or kTimedOut / kStopped. Throws TraciError("connect") when the host does not resolve.
// (The name lookup itself is getaddrinfo's, which has no deadline: give an address,
// not a name, for a host whose DNS may hang.)
int connect_once(const std::string& host, int port, WaitLimits& limits, WaitOutcome& outcome);

// Send or receive exactly `size` bytes within the limits; kDone when all went. A closed
// or reset connection throws TraciError(command, ..., kConnectionLost).
WaitOutcome send_all(int fd, const std::uint8_t* data, std::size_t size, WaitLimits& limits,
                     const char* command);
WaitOutcome recv_all(int fd, std::uint8_t* data, std::size_t size, WaitLimits& limits,
                     const char* command);

}  // namespace coopsim::sim_bridge::detail
