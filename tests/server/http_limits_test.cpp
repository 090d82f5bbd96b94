// The HTTP server against broken and hostile clients on real loopback sockets: an
// exclusive port, idle and half-open connections that must not starve the API, and POST
// bodies that are missing, empty or too large (answered at once, never read whole).
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "coopsim/common/error.hpp"
#include "coopsim/server/http_server.hpp"
#include "coopsim/test_support/temp_dir.hpp"
#include "raw_http.hpp"

namespace coopsim::server {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

class HttpLimits : public ::testing::Test {
 protected:
  void serve(HttpOptions o) {
    o.port = 0;
    o.allow_writes = true;
    server_ = std::make_unique<HttpServer>(runs_, o);
    server_->start_background();
  }
  int port() const { return server_->port(); }
  // The JSON body of a raw response ("" when there is none).
  static json body_of(const std::string& response) {
    const auto at = response.find("\r\n\r\n");
    return at == std::string::npos ? json() : json::parse(response.substr(at + 4), nullptr, false);
  }
  test_support::TempDir dir_;
  LiveRuns runs_{dir_ / "runs.db"};
  std::unique_ptr<HttpServer> server_;
};

// Before: httplib's SO_REUSEPORT let the second bind succeed and the kernel split the
// connections between the two servers' stores.
TEST_F(HttpLimits, SecondServerOnTheSamePortFailsToBind) {
  serve({});
  LiveRuns other(dir_ / "other.db");
  HttpOptions o;
  o.port = port();
  HttpServer second(other, o);
  try {
    second.bind();
    FAIL() << "a second server bound port " << port();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(port())), std::string::npos)
        << e.what();
  }
}

// Before: 8 workers and a 5 s wait per connection; 12 idle sockets delayed a GET by
// ~10 s. Now 16 workers serve it at once, and with more idle sockets than workers the
// read timeout frees them within a second.
TEST_F(HttpLimits, IdleAndHalfOpenConnectionsDoNotStarveTheApi) {
  HttpOptions o;
  o.read_timeout_s = 1;
  serve(o);
  for (const int idle : {12, 24}) {
    std::vector<int> fds;
    for (int k = 0; k < idle; ++k) {
      fds.push_back(test::connect_loopback(port()));
      ASSERT_GE(fds.back(), 0);
      if (k % 2) test::send_all(fds.back(), "GET /api/runs HTTP/1.1\r\nHost: x\r\n");  // half
    }
    std::this_thread::sleep_for(100ms);  // the server has accepted them all
    const auto [response, seconds] =
        test::exchange(port(), "GET /api/runs HTTP/1.1\r\nHost: x\r\n\r\n");
    EXPECT_EQ(response.substr(0, 15), "HTTP/1.1 200 OK") << idle << " idle: " << response;
    EXPECT_LT(seconds, idle < 16 ? 0.5 : 2.5) << idle << " idle sockets";
    // The server closed the idle ones (recv sees the end) after the read timeout.
    for (const int fd : fds) {
      test::read_until_close(fd, 3s);
      close(fd);
    }
  }
}

TEST_F(HttpLimits, IdleConnectionIsClosedAfterTheReadTimeout) {
  HttpOptions o;
  o.read_timeout_s = 1;
  serve(o);
  const int fd = test::connect_loopback(port());
  ASSERT_GE(fd, 0);
  const auto t0 = std::chrono::steady_clock::now();
  test::read_until_close(fd, 10s);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  close(fd);
  EXPECT_GT(s, 0.5);
  EXPECT_LT(s, 2.5);
}

// Before: a POST without Content-Length was read until the 5 s timeout and then got
// "no such endpoint"; a 100 MiB Content-Length was read (discarded) for 5 s, then 400.
TEST_F(HttpLimits, PostBodiesMissingEmptyOrTooLargeAreRefusedAtOnce) {
  HttpOptions o;
  o.max_body_bytes = 4096;
  serve(o);
  struct Case {
    std::string headers;
    int status;
    std::string error_part;
  };
  const std::vector<Case> cases = {
      {"", 400, "Content-Length is required"},
      {"Content-Length: 0\r\n", 400, "body must be a JSON object"},
      {"Content-Length: 12x\r\n", 400, "malformed Content-Length"},
      {"Transfer-Encoding: chunked\r\n", 400, "chunked"},
      {"Content-Length: 104857600\r\n", 413, "over the limit of 4096"},
      {"Content-Length: 4097\r\n", 413, "over the limit of 4096"},
  };
  for (const Case& c : cases) {
    const auto [response, seconds] =
        test::exchange(port(), "POST /api/runs HTTP/1.1\r\nHost: x\r\n" + c.headers + "\r\n");
    EXPECT_NE(response.find(" " + std::to_string(c.status) + " "), std::string::npos)
        << c.headers << response;
    const json body = body_of(response);
    ASSERT_TRUE(body.is_object() && body["error"].is_string()) << c.headers << response;
    EXPECT_NE(body["error"].get<std::string>().find(c.error_part), std::string::npos)
        << body.dump();
    EXPECT_LT(seconds, 1.0) << c.headers;
  }
  // Finish with an empty body is still fine (it has no required field), and a body
  // just under the limit is read.
  httplib::Client client("127.0.0.1", port());
  auto created =
      client.Post("/api/runs", R"({"scenario": "s", "method": "core"})", "application/json");
  ASSERT_TRUE(created);
  ASSERT_EQ(created->status, 201) << created->body;
  const std::string run = "/api/runs/" + json::parse(created->body)["id"].dump();
  auto finished = client.Post((run + "/finish").c_str(), "", "application/json");
  ASSERT_TRUE(finished);
  EXPECT_EQ(finished->status, 200) << finished->body;
  const std::string padded = R"({"status": "done", "pad": ")" + std::string(4000, 'x') + "\"}";
  auto resumed = client.Post((run + "/resume").c_str(), "", "application/json");
  ASSERT_TRUE(resumed);
  auto big = client.Post((run + "/finish").c_str(), padded, "application/json");
  ASSERT_TRUE(big);
  EXPECT_EQ(big->status, 200) << big->body;
}

}  // namespace
}  // namespace coopsim::server
