// The dashboard in a real headless Chromium: the page must show the run and update
// its numbers after more steps are ingested (it polls the JSON API). The screenshot
// lands in <build>/test_artifacts/dashboard*.png for a human to look at.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include "coopsim/server/http_server.hpp"
#include "coopsim/test_support/temp_dir.hpp"
#include "synthetic_run.hpp"

namespace coopsim::server {
namespace {

bool have_chromium() {
  return std::system("command -v chromium >/dev/null 2>&1") == 0;
}

// Runs chromium on the page; returns stdout (the DOM with --dump-dom).
std::string chromium(const std::string& profile, const std::string& mode, int port) {
  const std::string cmd =
      "timeout 120 chromium --headless --no-sandbox --disable-gpu "
      "--user-data-dir=" +
      profile +
      " --window-size=1280,900 "
      "--virtual-time-budget=5000 " +
      mode + " http://127.0.0.1:" + std::to_string(port) + "/ 2>/dev/null";
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  std::array<char, 4096> buf;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  pclose(p);
  return out;
}

// The text of the element with this id in a dumped DOM ("" when missing).
std::string element_text(const std::string& dom, const std::string& id) {
  std::smatch m;
  if (std::regex_search(dom, m, std::regex("id=\"" + id + "\"[^>]*>([^<]*)<"))) return m[1];
  return "";
}

TEST(DashboardChromium, ShowsTheRunAndUpdatesAfterMoreSteps) {
  if (!have_chromium()) GTEST_SKIP() << "chromium is not installed (apt-get install chromium)";
  test_support::TempDir dir;
  LiveRuns runs(dir / "runs.db");
  RunInfo info;
  info.scenario = "synthetic";
  info.method = "core";
  const auto id = runs.start(info);
  // Step 0 alone: AP 0.5 (one of two boxes), no message sent.
  runs.ingest(id, test::synthetic_step(0));
  HttpOptions o;
  o.port = 0;
  HttpServer http(runs, o);
  http.start_background();

  const std::filesystem::path art = std::filesystem::path(COOPSIM_BINARY_DIR) / "test_artifacts";
  std::filesystem::create_directories(art);
  const std::string dom1 = chromium(dir / "profile", "--dump-dom", http.port());
  ASSERT_NE(dom1.find("</html>"), std::string::npos) << "no DOM from chromium:\n" << dom1;
  EXPECT_EQ(element_text(dom1, "run-title"), "run " + std::to_string(id) + " · synthetic · core");
  EXPECT_EQ(element_text(dom1, "steps"), "1");
  EXPECT_EQ(element_text(dom1, "ap50"), "0.500");
  EXPECT_EQ(element_text(dom1, "kbpm"), "0.00");
  EXPECT_NE(dom1.find("partners 0"), std::string::npos);  // the per-condition table

  // Nine more steps: cumulative AP 0.75, step 9 sends 2 messages of 2 KB on average.
  for (int k = 1; k < 10; ++k) runs.ingest(id, test::synthetic_step(k));
  const std::string dom2 = chromium(dir / "profile", "--dump-dom", http.port());
  EXPECT_EQ(element_text(dom2, "steps"), "10");
  EXPECT_EQ(element_text(dom2, "ap50"), "0.750");
  EXPECT_EQ(element_text(dom2, "kbpm"), "2.00");
  EXPECT_EQ(element_text(dom2, "collisions"), "1");
  EXPECT_NE(dom2.find("outage during"), std::string::npos);

  const std::string shot = (art / "dashboard.png").string();
  std::filesystem::remove(shot);
  chromium(dir / "profile", "--screenshot=" + shot, http.port());
  EXPECT_TRUE(std::filesystem::exists(shot)) << "no screenshot at " << shot;
  std::printf("dashboard screenshot: %s\n", shot.c_str());
  http.stop();
}

// A run stored with markup in its names (the DDS path and old stores are not validated
// like POST /api/runs): the page must show it as text and run none of it. Before, the
// run list and the bucket table were built with innerHTML and the onerror ran.
TEST(DashboardChromium, ShowsHostileNamesAsText) {
  if (!have_chromium()) GTEST_SKIP() << "chromium is not installed (apt-get install chromium)";
  test_support::TempDir dir;
  LiveRuns runs(dir / "runs.db");
  const std::string payload = "<img src=x onerror=\"document.title='pwned'\">";
  RunInfo info;
  info.scenario = payload;
  info.method = payload;
  const auto id = runs.start(info);
  runs.ingest(id, test::synthetic_step(0));
  HttpOptions o;
  o.port = 0;
  HttpServer http(runs, o);
  http.start_background();
  const std::string dom = chromium(dir / "profile", "--dump-dom", http.port());
  ASSERT_NE(dom.find("</html>"), std::string::npos) << "no DOM from chromium:\n" << dom;
  EXPECT_NE(dom.find("<title>coopsim server</title>"), std::string::npos) << "a handler ran";
  EXPECT_EQ(dom.find("<img src=\"x\""), std::string::npos) << "markup became an element";
  // The title and the run list show the names as text (escaped in the dumped DOM).
  EXPECT_NE(dom.find("&lt;img src=x onerror=\"document.title='pwned'\"&gt;"), std::string::npos);
  EXPECT_NE(dom.find("<option value=\"" + std::to_string(id) + "\">run " + std::to_string(id) +
                     " &lt;img"),
            std::string::npos)
      << dom;
  http.stop();
}

}  // namespace
}  // namespace coopsim::server
