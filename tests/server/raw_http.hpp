#pragma once
// Raw loopback sockets for the HTTP robustness tests: what a broken or hostile client
// sends (nothing, half a request, a lying Content-Length), which httplib::Client cannot.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>

namespace coopsim::server::test {

// A connected socket to 127.0.0.1:port, or -1.
inline int connect_loopback(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (fd < 0 || connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    if (fd >= 0) close(fd);
    return -1;
  }
  return fd;
}

inline bool send_all(int fd, const std::string& data) {
  return send(fd, data.data(), data.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(data.size());
}

// Everything the server sends until it closes or `timeout` passes.
inline std::string read_until_close(int fd, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  std::string out;
  char buf[4096];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        end - std::chrono::steady_clock::now());
    pollfd p{fd, POLLIN, 0};
    if (left.count() <= 0 || poll(&p, 1, static_cast<int>(left.count())) <= 0) return out;
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    if (n <= 0) return out;
    out.append(buf, static_cast<std::size_t>(n));
  }
}

// One request on a fresh connection: the whole response and the seconds it took.
inline std::pair<std::string, double> exchange(int port, const std::string& request) {
  const auto t0 = std::chrono::steady_clock::now();
  const int fd = connect_loopback(port);
  if (fd < 0) return {"", -1};
  send_all(fd, request);
  std::string response = read_until_close(fd, std::chrono::seconds(20));
  close(fd);
  return {response, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

}  // namespace coopsim::server::test
