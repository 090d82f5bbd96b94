// The total per-request deadline on real loopback sockets. Before, only each read had a
// timeout: a client sending one byte every 250 ms (well inside the 5 s read timeout)
// kept its connection, and its worker, for as long as it liked. Now a connection still
// open request_deadline_s after it was accepted is closed, and other clients are served
// meanwhile.
#include <gtest/gtest.h>
#include <poll.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "coopsim/common/error.hpp"
#include "coopsim/server/http_server.hpp"
#include "coopsim/test_support/temp_dir.hpp"
#include "raw_http.hpp"

namespace coopsim::server {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// Sends a request that never ends, one byte per 250 ms, until the server closes the
// connection or `give_up` passes; returns the seconds from connect to the close (or
// `give_up` when it stayed open).
double trickle_until_closed(int port, std::chrono::seconds give_up) {
  const auto t0 = Clock::now();
  const int fd = test::connect_loopback(port);
  if (fd < 0) return -1.0;
  test::send_all(fd, "GET /api/runs HTTP/1.1\r\nHost: x\r\nX-Slow: ");
  while (Clock::now() - t0 < give_up) {
    pollfd p{fd, POLLIN, 0};
    // Readable: the server closed it (recv 0) or answered before closing.
    if (poll(&p, 1, 0) > 0 && (p.revents & (POLLIN | POLLHUP | POLLERR))) break;
    if (!test::send_all(fd, "a")) break;
    std::this_thread::sleep_for(250ms);
  }
  close(fd);
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

TEST(HttpDeadline, TricklingClientIsClosedAtTheDeadlineWhileOthersAreServed) {
  test_support::TempDir dir;
  LiveRuns runs(dir / "runs.db");
  HttpOptions o;
  o.port = 0;
  o.read_timeout_s = 5;
  o.request_deadline_s = 2.0;
  o.workers = 3;
  HttpServer server(runs, o);
  server.start_background();
  const int port = server.port();

  std::vector<double> closed_after_s(2, 0.0);
  std::vector<std::thread> tricklers;
  for (std::size_t k = 0; k < closed_after_s.size(); ++k)
    tricklers.emplace_back([&, k] { closed_after_s[k] = trickle_until_closed(port, 8s); });

  // Two of three workers held by tricklers: a normal request is still answered at once.
  std::this_thread::sleep_for(500ms);
  const auto [response, seconds] =
      test::exchange(port, "GET /api/runs HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(response.substr(0, 15), "HTTP/1.1 200 OK") << response;
  EXPECT_LT(seconds, 0.5);

  for (auto& t : tricklers) t.join();
  for (const double s : closed_after_s) {
    EXPECT_GT(s, 1.5) << "closed before the 2 s deadline";
    EXPECT_LT(s, 2.0 + 1.0) << "still open past the 2 s deadline (+ scan and margin)";
  }
  // And the workers they held serve again.
  const auto after = test::exchange(port, "GET /api/runs HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(after.first.substr(0, 15), "HTTP/1.1 200 OK") << after.first;
}

TEST(HttpDeadline, DeadlineMustBePositive) {
  test_support::TempDir dir;
  LiveRuns runs(dir / "runs.db");
  HttpOptions o;
  o.request_deadline_s = 0.0;
  EXPECT_THROW(HttpServer(runs, o), Error);
}

}  // namespace
}  // namespace coopsim::server
