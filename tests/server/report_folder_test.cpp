// `coopsim report <run folder>` on a plain `coopsim run` output (no store): the real
// binaries, a real 30-step run of the default scenario (~6 s), report.md numbers equal
// to summary.json's, SVG plots whose labels are text and do not overlap; summary.json
// names the commit and the machine; a folder that is no run and a broken log are errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <regex>
#include <sstream>

#include "coopsim/common/build_info.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::server {
namespace {

namespace fs = std::filesystem;

struct Ran {
  int code = -1;
  std::string output;
};

Ran coopsim(const std::string& args, const fs::path& log) {
  const std::string cmd =
      std::string(COOPSIM_BINARY_DIR) + "/bin/coopsim " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string fixed3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

TEST(ReportFolder, PlainRunFolderGetsReportAndSvgPlots) {
  test_support::TempDir dir;
  const fs::path run = fs::path(dir.str()) / "run30";
  const Ran r = coopsim(std::string("run ") + COOPSIM_SOURCE_DIR +
                            "/scenarios/urban_grid/scenario.yaml --steps 30 --out " + run.string(),
                        dir / "run.log");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto summary = nlohmann::json::parse(slurp(run / "summary.json"));
  const std::string commit = summary.at("git_commit");
  EXPECT_TRUE(std::regex_match(commit, std::regex("^[0-9a-f]{40}(\\+dirty)?$"))) << commit;
  EXPECT_EQ(summary.at("machine").at("fingerprint"), machine_fingerprint());
  EXPECT_GT(summary.at("machine").at("cores").get<int>(), 0);

  const Ran rep = coopsim("report " + run.string(), dir / "report.log");
  ASSERT_EQ(rep.code, 0) << rep.output;
  const std::string md = slurp(run / "report.md");
  EXPECT_NE(md.find("# coopsim report: run30 (core)"), std::string::npos) << md;
  EXPECT_NE(md.find("| git commit | " + commit + " |"), std::string::npos) << md;
  EXPECT_NE(md.find("| machine | " + machine_info().cpu_model), std::string::npos) << md;
  EXPECT_NE(md.find("| AP@0.5 | " + fixed3(summary["ap50"]["value"]) + " |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| timings.jsonl | " + std::to_string(summary["frames_scored"].get<int>()) +
                    " lines |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| delivered |"), std::string::npos) << md;  // link outcomes table
  for (const char* name : {"timing.svg", "timing_over_steps.svg", "kb_over_steps.svg",
                           "detection_over_steps.svg", "links_over_steps.svg"}) {
    EXPECT_NE(md.find(std::string("![") + name + "](" + name + ")"), std::string::npos) << name;
    pugi::xml_document doc;
    EXPECT_TRUE(doc.load_file((run / name).c_str())) << name;
  }
  // The chart whose labels ran into each other: every stage a <text> of its own, and
  // neighbours apart (rotated: perpendicular distance of a line of text at least).
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file((run / "timing.svg").c_str()));
  std::vector<std::pair<double, std::string>> labels;
  bool rotated = false;
  for (const auto& n : doc.select_nodes("//text[@class='category']")) {
    labels.push_back({n.node().attribute("x").as_double(), n.node().text().get()});
    rotated = std::string(n.node().attribute("transform").value()).find("rotate(-45") == 0;
  }
  ASSERT_GE(labels.size(), 8u);
  const std::vector<std::string> stages = {"compress_ms", "decompress_warp_ms", "encode_ms",
                                           "heads_ms", "raycast_all_ms"};
  for (const auto& s : stages)
    EXPECT_NE(std::find_if(labels.begin(), labels.end(), [&](auto& l) { return l.second == s; }),
              labels.end())
        << s;
  for (std::size_t i = 1; i < labels.size(); ++i) {
    const double dx = labels[i].first - labels[i - 1].first;
    if (rotated)
      EXPECT_GE(dx * std::sqrt(0.5), 12.0) << labels[i].second;
    else
      EXPECT_GE(dx, 3.9 * (labels[i].second.size() + labels[i - 1].second.size()));
  }

  // Side by side with another folder of the same name: labelled by full paths.
  const fs::path other = fs::path(dir.str()) / "copy" / "run30";
  fs::create_directories(other.parent_path());
  fs::copy(run, other);
  const Ran cmp =
      coopsim("report " + run.string() + " --compare " + other.string() + " --out " + (dir / "cmp"),
              dir / "cmp.log");
  ASSERT_EQ(cmp.code, 0) << cmp.output;
  EXPECT_NE(slurp(dir / "cmp/report.md").find(" vs " + other.string() + " (core)"),
            std::string::npos);
}

TEST(ReportFolder, NotARunFolderOrABrokenLogIsAnError) {
  test_support::TempDir dir;
  fs::create_directories(dir / "empty");
  Ran r = coopsim("report " + (dir / "empty"), dir / "a.log");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("summary.json"), std::string::npos) << r.output;

  fs::create_directories(dir / "broken");
  std::ofstream(dir / "broken/summary.json") << R"({"method":"core","steps":2})";
  std::ofstream(dir / "broken/timings.jsonl") << "{\"agent\":\"cav0\",\"step\":1,\"a_ms\":1}\n"
                                              << "not json\n";
  r = coopsim("report " + (dir / "broken"), dir / "b.log");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("timings.jsonl:2"), std::string::npos) << r.output;

  // Only a summary: the report is written, and says which plots had nothing to draw.
  fs::remove(dir / "broken/timings.jsonl");
  r = coopsim("report " + (dir / "broken"), dir / "c.log");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string md = slurp(dir / "broken/report.md");
  EXPECT_NE(md.find("| timings.jsonl | missing |"), std::string::npos) << md;
  EXPECT_NE(md.find("Not drawn: timing.svg"), std::string::npos) << md;
  EXPECT_NE(md.find("| git commit | n/a |"), std::string::npos) << md;
}

}  // namespace
}  // namespace coopsim::server
