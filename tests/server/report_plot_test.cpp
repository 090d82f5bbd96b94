// Plots: tick placement and pixels where a correct (eval PNG) plot must put them.
// Reports: report.md numbers from a store fed by known streams, the commit and machine
// of the run, SVG plots with their labels as text, CLI exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <pugixml.hpp>
#include <regex>
#include <sstream>

#include "coopsim/common/build_info.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/server/live_scorer_runs.hpp"
#include "coopsim/server/plot.hpp"
#include "coopsim/server/report.hpp"
#include "coopsim/test_support/temp_dir.hpp"
#include "synthetic_run.hpp"

namespace coopsim::server {
namespace {

TEST(Plot, NiceTicks) {
  const auto t = nice_ticks(0.0, 1.0, 5);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(t[1], 0.2);
  EXPECT_NEAR(t[5], 1.0, 1e-12);
  const auto u = nice_ticks(0.0, 730.0, 5);  // step 200 covers 730 with 0..800
  EXPECT_DOUBLE_EQ(u[1], 200.0);
  EXPECT_DOUBLE_EQ(u.back(), 800.0);
  const auto v = nice_ticks(3.0, 3.0, 5);  // degenerate range still gives an axis
  EXPECT_GE(v.size(), 2u);
}

TEST(Plot, LineAndBarPixelsLandWhereTheDataSays) {
  // y = x on [0, 1]: axes 0..1 both ways; plot area x 70..700, y 40..380.
  LinePlot p{"T", "x", "y", {{"diag", {0.0, 1.0}, {0.0, 1.0}}}, true};
  const Image img = render_line_plot(p, 720, 440);
  ASSERT_EQ(img.width, 720);
  const auto c = series_colour(0);
  auto is = [&](int x, int y, Rgb rgb) {
    const auto* px = img.at(x, y);
    return px[0] == rgb[0] && px[1] == rgb[1] && px[2] == rgb[2];
  };
  EXPECT_TRUE(is(385, 210, c));  // midpoint (0.5, 0.5) on the line
  EXPECT_FALSE(is(385, 100, c));
  EXPECT_THROW(render_line_plot(LinePlot{"bad", "", "", {{"s", {1, 2}, {1}}}, true}), Error);

  // Bars of 1 and 2 on a 0..2 axis: the second is twice as high.
  BarPlot b{"B", "v", {"g"}, {"one", "two"}, {{1.0}, {2.0}}};
  const Image bars = render_bar_plot(b, 720, 440);
  auto column_height = [&](int x, Rgb rgb) {
    int n = 0;
    for (int y = 0; y < bars.height; ++y) {
      const auto* px = bars.at(x, y);
      n += px[0] == rgb[0] && px[1] == rgb[1] && px[2] == rgb[2];
    }
    return n;
  };
  // Group slot 70..700, bars of 252 px from 133: first ~ x 259, second ~ x 511.
  const int h1 = column_height(259, series_colour(0)), h2 = column_height(511, series_colour(1));
  EXPECT_NEAR(h1, 170, 2);  // 340 px for 2.0
  EXPECT_NEAR(h2, 340, 2);
  EXPECT_THROW(render_bar_plot(BarPlot{"bad", "", {"a"}, {"s"}, {{1.0, 2.0}}}), Error);
}

// Three runs of one scenario: core at ratio 0.81 and 0.25 (a quarter of the bytes),
// late fusion with no collision.
std::int64_t store_run(LiveRuns& runs, const std::string& method, const std::string& config,
                       double bytes_scale, bool collisions) {
  RunInfo info;
  info.scenario = "town";
  info.method = method;
  info.config_json = config;
  const auto id = runs.start(info);
  for (int k = 0; k < 10; ++k) {
    StepRecord r = test::synthetic_step(k);
    for (auto& m : r.cavs[0].sent) m.bytes = static_cast<std::uint64_t>(m.bytes * bytes_scale);
    if (!collisions) r.safety.collisions = 0;
    runs.ingest(id, r);
  }
  runs.finish(id);
  return id;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Report, MarkdownAndPlotsFromTheStore) {
  test_support::TempDir dir;
  const std::string db = dir / "coopsim_runs.db";
  LiveRuns runs(db);
  const auto a = store_run(runs, "core", R"({"ratio":0.81})", 1.0, true);
  const auto b = store_run(runs, "core", R"({"ratio":0.25})", 0.25, true);
  store_run(runs, "late", "{}", 0.5, false);
  ReportOptions o;
  o.db_path = db;
  o.run_id = a;
  o.compare_id = b;
  o.out_dir = dir / "out";
  const ReportFiles files = write_report(o);
  const std::string md = slurp(files.markdown);
  EXPECT_NE(md.find("# coopsim report: run 1 (core) vs run 2 (core)"), std::string::npos) << md;
  EXPECT_NE(md.find("| AP@0.5 | 0.750 | 0.750 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| bytes per message (mean / p95) | 2000.0 / 3000.0 | 500.0 / 750.0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 0 | 0.500 / 0.500 (5) | 0.500 / 0.500 (5) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| during | 0.667 / 0.667 (3) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| inference | 14.50 | 14.50 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| lost | 10 | 10 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 3 | late | `{}` | 1.00 |"), std::string::npos) << md;  // 2000 B * 0.5
  // The commit and machine that recorded the runs.
  EXPECT_TRUE(std::regex_search(md, std::regex(R"(\| git commit \| [0-9a-f]{40}(\+dirty)? \|)")))
      << md;
  EXPECT_NE(md.find("| machine | " + machine_info().cpu_model + ", "), std::string::npos) << md;
  const std::vector<std::string> names = {
      "ap_vs_bytes.svg",   "ap_vs_loss.svg",     "ap_vs_partners.svg", "ap_over_steps.svg",
      "kb_over_steps.svg", "rtf_over_steps.svg", "safety.svg",         "timing.svg"};
  ASSERT_EQ(files.plots.size(), names.size()) << md;
  EXPECT_TRUE(files.not_drawn.empty());
  std::map<std::string, std::vector<std::string>> texts;  // file -> its <text> contents
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(std::filesystem::path(files.plots[i]).filename(), names[i]);
    EXPECT_NE(md.find("![" + names[i] + "](" + names[i] + ")"), std::string::npos) << names[i];
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_file(files.plots[i].c_str())) << files.plots[i];
    for (const auto& n : doc.select_nodes("//text"))
      texts[names[i]].push_back(n.node().text().get());
  }
  auto has = [&](const std::string& file, const std::string& text) {
    const auto& t = texts[file];
    return std::find(t.begin(), t.end(), text) != t.end();
  };
  EXPECT_TRUE(has("timing.svg", "inference"));  // the stage name as real text
  EXPECT_TRUE(has("timing.svg", "run 1 (core)") && has("timing.svg", "run 2 (core)"));
  EXPECT_TRUE(has("safety.svg", "late") && has("safety.svg", "hard brakes"));
  EXPECT_TRUE(has("ap_vs_bytes.svg", "run 3"));
  EXPECT_TRUE(has("rtf_over_steps.svg", "real-time factor"));
  // Kept for a human to look at; the folder does not exist in a fresh build tree.
  const auto artifacts = std::filesystem::path(COOPSIM_BINARY_DIR) / "test_artifacts" / "report";
  std::filesystem::create_directories(artifacts);
  std::filesystem::copy(
      o.out_dir, artifacts,
      std::filesystem::copy_options::overwrite_existing | std::filesystem::copy_options::recursive);
  o.run_id = 99;
  EXPECT_THROW(write_report(o), Error);
}

int run_cli(const std::string& args) {
  const std::string cmd =
      std::string(COOPSIM_BINARY_DIR) + "/bin/coopsim report " + args + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Report, CliExitCodes) {
  test_support::TempDir dir;
  const std::string db = dir / "coopsim_runs.db";
  {
    LiveRuns runs(db);
    store_run(runs, "core", "{}", 1.0, true);
  }
  EXPECT_EQ(run_cli("1 --db " + db + " --out " + (dir / "r1")), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "r1/report.md"));
  EXPECT_EQ(run_cli(dir.str()), 0);  // run folder: newest run, report written into it
  EXPECT_TRUE(std::filesystem::exists(dir / "report.md"));
  EXPECT_EQ(run_cli("7 --db " + db), 1);                    // unknown run
  EXPECT_EQ(run_cli("1 --db " + (dir / "missing.db")), 1);  // no store
  EXPECT_EQ(run_cli("1 --db " + db + " --compare x"), 2);   // usage
  EXPECT_EQ(run_cli("not-a-dir"), 2);
}

}  // namespace
}  // namespace coopsim::server
