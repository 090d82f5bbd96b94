// What POST /api/runs and .../finish may store: known method names, bounded plain
// names, known statuses; and the dashboard that shows stored strings only as text.
// (dashboard_chromium_test.cpp renders a hostile run in a real browser.)
#include <gtest/gtest.h>
#include <httplib.h>

#include <nlohmann/json.hpp>

#include "coopsim/common/method_names.hpp"
#include "coopsim/server/http_server.hpp"
#include "coopsim/server/run_store.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::server {
namespace {

using nlohmann::json;

class HttpRunFields : public ::testing::Test {
 protected:
  void SetUp() override {
    HttpOptions o;
    o.port = 0;
    o.allow_writes = true;
    server_ = std::make_unique<HttpServer>(runs_, o);
    server_->start_background();
    client_ = std::make_unique<httplib::Client>("127.0.0.1", server_->port());
  }
  std::pair<int, std::string> post(const std::string& path, const json& body) {
    auto res = client_->Post(path.c_str(), body.dump(), "application/json");
    EXPECT_TRUE(res) << path;
    return res ? std::pair{res->status, res->body} : std::pair{-1, std::string()};
  }
  test_support::TempDir dir_;
  LiveRuns runs_{dir_ / "runs.db"};
  std::unique_ptr<HttpServer> server_;
  std::unique_ptr<httplib::Client> client_;
};

// Before: all of these were stored (201) and the dashboard inserted the method with
// innerHTML, so `<img src=x onerror=...>` ran in every viewer's browser.
TEST_F(HttpRunFields, RejectsUnknownMethodsAndMarkupInNames) {
  const std::string xss = "<img src=x onerror=alert(1)>";
  const std::vector<json> bad = {
      {{"scenario", xss}, {"method", "core"}},
      {{"scenario", "town"}, {"method", xss}},
      {{"scenario", "town"}, {"method", "Core"}},
      {{"scenario", "town"}, {"method", "core"}, {"git_commit", "abc\"<"}},
      {{"scenario", std::string(129, 'a')}, {"method", "core"}},
      {{"scenario", "town"}, {"method", "core"}, {"git_commit", std::string(65, 'f')}},
  };
  for (const json& b : bad) {
    const auto [status, body] = post("/api/runs", b);
    EXPECT_EQ(status, 400) << b.dump();
    EXPECT_EQ(body.find("<img"), std::string::npos) << "the error echoes markup: " << body;
  }
  EXPECT_TRUE(RunStore(runs_.db_path()).runs().empty());
  // Every name of the one table (common/method_names.hpp) and nothing else.
  std::vector<std::string> methods(kModelMethodNames.begin(), kModelMethodNames.end());
  methods.insert(methods.end(), kGtMethodNames.begin(), kGtMethodNames.end());
  ASSERT_EQ(methods.size(), 12u);  // 10 model methods (4 added by issue 17) + 2 ground truth
  for (const std::string& method : methods) {
    const auto [status, body] = post("/api/runs", {{"scenario", "scenarios/town_05.v2"},
                                                   {"method", method},
                                                   {"git_commit", "1e33eb7-dirty"}});
    EXPECT_EQ(status, 201) << method << body;
  }
  EXPECT_EQ(post("/api/runs", {{"scenario", std::string(128, 'a')}, {"method", "core"}}).first,
            201);
}

TEST_F(HttpRunFields, FinishTakesOnlyKnownStatuses) {
  const auto [created, body] = post("/api/runs", {{"scenario", "s"}, {"method", "late"}});
  ASSERT_EQ(created, 201);
  const std::string run = "/api/runs/" + json::parse(body)["id"].dump();
  EXPECT_EQ(post(run + "/finish", {{"status", "<b>done</b>"}}).first, 400);
  EXPECT_EQ(post(run + "/finish", {{"status", "interrupted"}}).first, 200);
  EXPECT_EQ(RunStore(runs_.db_path()).runs().at(0).status, "interrupted");
}

TEST_F(HttpRunFields, DashboardInsertsNoMarkupFromData) {
  auto page = client_->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->body.find("innerHTML"), std::string::npos);
  EXPECT_EQ(page->body.find("outerHTML"), std::string::npos);
  EXPECT_EQ(page->body.find("insertAdjacentHTML"), std::string::npos);
  EXPECT_EQ(page->body.find("document.write"), std::string::npos);
  EXPECT_NE(page->body.find("textContent"), std::string::npos);
}

}  // namespace
}  // namespace coopsim::server
