#include "http_deadline.hpp"

#include <arpa/inet.h>
#include <dirent.h>
#include <netinet/in.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <set>
#include <string>

namespace coopsim::server {

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int port_of(const sockaddr_storage& a) {
  if (a.ss_family == AF_INET) return ntohs(reinterpret_cast<const sockaddr_in&>(a).sin_port);
  if (a.ss_family == AF_INET6) return ntohs(reinterpret_cast<const sockaddr_in6&>(a).sin6_port);
  return -1;
}

// The socket's inode when `fd` is a TCP socket with a peer on local port `port`, else 0.
std::uint64_t server_connection_inode(int fd, int port) {
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISSOCK(st.st_mode)) return 0;
  sockaddr_storage local{}, peer{};
  socklen_t n = sizeof local;
  if (getsockname(fd, reinterpret_cast<sockaddr*>(&local), &n) != 0 || port_of(local) != port)
    return 0;
  n = sizeof peer;
  if (getpeername(fd, reinterpret_cast<sockaddr*>(&peer), &n) != 0) return 0;  // the listener
  return static_cast<std::uint64_t>(st.st_ino);
}

// Shuts the connection down if `fd` still is socket `inode` (it may have been closed and
// its number reused since the scan): the dup holds the socket while it is checked.
bool shut_down_if_same(int fd, std::uint64_t inode) {
  const int d = dup(fd);
  if (d < 0) return false;
  struct stat st {};
  const bool same = fstat(d, &st) == 0 && static_cast<std::uint64_t>(st.st_ino) == inode;
  if (same) shutdown(d, SHUT_RDWR);
  close(d);
  return same;
}

}  // namespace

ConnectionDeadline::ConnectionDeadline(int port, double deadline_s)
    : port_(port), deadline_s_(deadline_s), thread_([this] { run(); }) {}

ConnectionDeadline::~ConnectionDeadline() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void ConnectionDeadline::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, std::chrono::milliseconds(kScanMs), [this] { return stopping_; }))
    scan();
}

void ConnectionDeadline::scan() {
  DIR* dir = opendir("/proc/self/fd");
  if (dir == nullptr) return;
  const double now = now_s();
  std::set<std::uint64_t> seen;
  while (const dirent* e = readdir(dir)) {
    char* end = nullptr;
    const long fd = std::strtol(e->d_name, &end, 10);
    if (end == e->d_name || *end != '\0' || fd == dirfd(dir)) continue;
    const std::uint64_t inode = server_connection_inode(static_cast<int>(fd), port_);
    if (inode == 0) continue;
    seen.insert(inode);
    const double first = first_seen_s_.emplace(inode, now).first->second;
    if (now - first < deadline_s_) continue;
    if (shut_down_if_same(static_cast<int>(fd), inode)) {
      ++cut_;
      first_seen_s_[inode] = now;  // if the worker is slow to close it, not cut again at once
      spdlog::warn("http: a connection to port {} closed after its {} s request deadline", port_,
                   deadline_s_);
    }
  }
  closedir(dir);
  for (auto it = first_seen_s_.begin(); it != first_seen_s_.end();)
    it = seen.count(it->first) ? std::next(it) : first_seen_s_.erase(it);
}

}  // namespace coopsim::server
