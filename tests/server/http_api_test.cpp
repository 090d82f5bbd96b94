// The HTTP API on a real loopback socket: every endpoint's status code and JSON shape,
// 400 for malformed ids and query parameters, 404 for unknown runs/paths, 403 for
// writes without --allow-writes, and the write endpoints when allowed.
#include <gtest/gtest.h>
#include <httplib.h>

#include <nlohmann/json.hpp>

#include "coopsim/common/error.hpp"
#include "coopsim/server/http_server.hpp"
#include "coopsim/test_support/temp_dir.hpp"
#include "synthetic_run.hpp"

namespace coopsim::server {
namespace {

using nlohmann::json;

class HttpApi : public ::testing::Test {
 protected:
  void SetUp() override {
    runs_ = std::make_unique<LiveRuns>(dir_ / "runs.db");
    RunInfo info;
    info.scenario = "synthetic";
    info.method = "core";
    id_ = runs_->start(info);
    for (int k = 0; k < 10; ++k) runs_->ingest(id_, test::synthetic_step(k));
  }
  void serve(bool allow_writes) {
    HttpOptions o;
    o.port = 0;
    o.allow_writes = allow_writes;
    server_ = std::make_unique<HttpServer>(*runs_, o);
    server_->start_background();
    client_ = std::make_unique<httplib::Client>("127.0.0.1", server_->port());
  }
  // Status and parsed JSON body of a GET (the body must be JSON).
  std::pair<int, json> get(const std::string& path) {
    auto res = client_->Get(path.c_str());
    EXPECT_TRUE(res) << path;
    if (!res) return {-1, json()};
    EXPECT_EQ(res->get_header_value("Content-Type"), "application/json") << path;
    return {res->status, json::parse(res->body)};
  }
  std::pair<int, json> post(const std::string& path, const std::string& body) {
    auto res = client_->Post(path.c_str(), body, "application/json");
    EXPECT_TRUE(res) << path;
    if (!res) return {-1, json()};
    return {res->status, json::parse(res->body)};
  }
  test_support::TempDir dir_;
  std::unique_ptr<LiveRuns> runs_;
  std::int64_t id_ = 0;
  std::unique_ptr<HttpServer> server_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(HttpApi, ReadEndpoints) {
  serve(false);
  const std::string run = "/api/runs/" + std::to_string(id_);
  auto page = client_->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<canvas"), std::string::npos);
  EXPECT_EQ(page->body.find("http://"), std::string::npos);  // no external resources

  auto [s1, runs] = get("/api/runs");
  EXPECT_EQ(s1, 200);
  ASSERT_EQ(runs["runs"].size(), 1u);
  EXPECT_EQ(runs["runs"][0]["id"], id_);
  EXPECT_EQ(runs["runs"][0]["method"], "core");
  EXPECT_EQ(runs["runs"][0]["live"], true);

  auto [s2, summary] = get(run);
  EXPECT_EQ(s2, 200);
  EXPECT_EQ(summary["steps"], 10);
  EXPECT_EQ(summary["status"], "running");
  EXPECT_EQ(summary["totals"]["messages"], 10);
  EXPECT_EQ(summary["totals"]["drops"]["lost"], 10);
  EXPECT_DOUBLE_EQ(summary["totals"]["min_ttc_s"].get<double>(), 1.2);

  auto [s3, metrics] = get(run + "/metrics?from=2&to=4");
  EXPECT_EQ(s3, 200);
  ASSERT_EQ(metrics["metrics"].size(), 3u);
  EXPECT_EQ(metrics["metrics"][0]["step"], 2);
  // steps 0..4: 3 of 6 GT found on even steps, 4 of 4 on odd ones -> 7 / 10.
  EXPECT_DOUBLE_EQ(metrics["metrics"][2]["ap50"].get<double>(), 0.7);
  EXPECT_EQ(get(run + "/metrics").second["metrics"].size(), 10u);
  EXPECT_EQ(get(run + "/metrics?from=9").second["metrics"].size(), 1u);

  auto [s4, buckets] = get(run + "/buckets");
  EXPECT_EQ(s4, 200);
  ASSERT_TRUE(buckets["buckets"].contains("outage"));
  EXPECT_EQ(buckets["buckets"]["outage"].size(), 3u);
  EXPECT_DOUBLE_EQ(buckets["buckets"]["all"][0]["ap50"].get<double>(), 0.75);

  auto png = client_->Get((run + "/frame.png").c_str());
  ASSERT_TRUE(png);
  EXPECT_EQ(png->status, 200);
  EXPECT_EQ(png->get_header_value("Content-Type"), "image/png");
  EXPECT_EQ(png->body.substr(1, 3), "PNG");
}

TEST_F(HttpApi, ErrorStatusCodes) {
  serve(false);
  const std::string run = "/api/runs/" + std::to_string(id_);
  for (const std::string bad :
       {"from=abc", "from=-1", "to=1.5", "from=5&to=2", "from=", "to=99999999999999999999"}) {
    auto [status, body] = get(run + "/metrics?" + bad);
    EXPECT_EQ(status, 400) << bad;
    EXPECT_TRUE(body["error"].is_string()) << bad;
  }
  EXPECT_EQ(get("/api/runs/abc").first, 400);
  EXPECT_EQ(get("/api/runs/abc/buckets").first, 400);
  for (const std::string path : {"/api/runs/99", "/api/runs/99/metrics", "/api/runs/99/buckets",
                                 "/api/runs/99/frame.png", "/api/nothing"}) {
    auto [status, body] = get(path);
    EXPECT_EQ(status, 404) << path;
    EXPECT_TRUE(body["error"].is_string()) << path;
  }
  // A run without steps has no frame yet.
  RunInfo info;
  info.scenario = "s", info.method = "m";
  const auto empty = runs_->start(info);
  EXPECT_EQ(get("/api/runs/" + std::to_string(empty) + "/frame.png").first, 404);
  // No state change without --allow-writes.
  EXPECT_EQ(post("/api/runs", R"({"scenario": "s", "method": "m"})").first, 403);
  EXPECT_EQ(post(run + "/steps", step_record_to_json(test::synthetic_step(10))).first, 403);
  EXPECT_EQ(post(run + "/finish", "").first, 403);
  EXPECT_EQ(get(run).second["steps"], 10);
}

TEST_F(HttpApi, WriteEndpointsWhenAllowed) {
  serve(true);
  auto [s1, created] =
      post("/api/runs", R"({"scenario": "town", "method": "late", "git_commit": "f00"})");
  EXPECT_EQ(s1, 201);
  const std::string run = "/api/runs/" + std::to_string(created["id"].get<std::int64_t>());
  EXPECT_EQ(post("/api/runs", "[1]").first, 400);
  EXPECT_EQ(post("/api/runs", R"({"scenario": "x"})").first, 400);
  auto [s2, row] = post(run + "/steps", step_record_to_json(test::synthetic_step(0)));
  EXPECT_EQ(s2, 200);
  EXPECT_DOUBLE_EQ(row["ap50"].get<double>(), 0.5);
  EXPECT_EQ(post(run + "/steps", step_record_to_json(test::synthetic_step(0))).first, 409);
  EXPECT_EQ(post(run + "/steps", R"({"step": 1, "cavs": "x"})").first, 400);
  EXPECT_EQ(post("/api/runs/77/steps", step_record_to_json(test::synthetic_step(1))).first, 404);
  EXPECT_EQ(post(run + "/finish", R"({"status": "failed"})").first, 200);
  EXPECT_EQ(get(run).second["status"], "failed");
  EXPECT_EQ(post(run + "/steps", step_record_to_json(test::synthetic_step(1))).first, 409);
  auto [s3, resumed] = post(run + "/resume", "");
  EXPECT_EQ(s3, 200);
  EXPECT_EQ(resumed["last_step"], 0);
  EXPECT_EQ(post(run + "/steps", step_record_to_json(test::synthetic_step(1))).first, 200);
  EXPECT_DOUBLE_EQ(get(run + "/metrics?from=1").second["metrics"][0]["ap50"].get<double>(), 0.75);
}

TEST(HttpAddress, ParsesHostPortAndRejectsTheRest) {
  const HttpOptions o = parse_http_address("0.0.0.0:9000", "--http");
  EXPECT_EQ(o.host, "0.0.0.0");
  EXPECT_EQ(o.port, 9000);
  for (const char* bad : {"9000", ":9000", "host:", "h:70000", "h:12a", "h:123456"})
    EXPECT_THROW(parse_http_address(bad, "--http"), UsageError) << bad;
}

}  // namespace
}  // namespace coopsim::server
