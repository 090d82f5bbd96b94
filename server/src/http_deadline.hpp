#pragma once
// A total deadline per connection of the HTTP server. httplib bounds each read (the
// read timeout), not a request: a client that sends one byte a second never hits the
// read timeout and held its worker forever, and enough of them hold every worker.
//
// httplib (0.11) gives no hook on its accepted sockets, so a watchdog thread finds them
// itself: every kScanMs it lists this process's file descriptors and takes the TCP
// sockets connected on the server's local port (the listening socket has no peer; a
// client in this process has another local port). One older than the deadline is shut
// down (SHUT_RDWR): the worker's blocked read returns, httplib closes the connection and
// the worker takes the next one. Sockets are known by inode, not by number, and shut
// down through a dup() checked against that inode, so a number that was closed and
// reused by a new connection is never cut for the old one's age.
//
// One request per connection (http_server.cpp), so the deadline bounds one request:
// receiving it, handling it, sending the answer.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <thread>

namespace coopsim::server {

class ConnectionDeadline {
 public:
  static constexpr int kScanMs = 100;  // the deadline's resolution

  // Starts the watchdog for connections on local TCP port `port`.
  ConnectionDeadline(int port, double deadline_s);
  ~ConnectionDeadline();  // stops and joins the watchdog
  ConnectionDeadline(const ConnectionDeadline&) = delete;
  ConnectionDeadline& operator=(const ConnectionDeadline&) = delete;

  std::uint64_t cut_connections() const { return cut_.load(); }

 private:
  void run();
  void scan();

  const int port_;
  const double deadline_s_;
  std::map<std::uint64_t, double> first_seen_s_;  // socket inode -> when first seen
  std::atomic<std::uint64_t> cut_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace coopsim::server
