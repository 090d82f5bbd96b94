// A run that scores no CAV-step (no CAVs, or CAV ids that never appear in SUMO) fails:
// summary.json is written with "error" and an undefined AP saying why, and `coopsim run`
// prints the summary line with the AP undefined, then the cause, and exits 1. Before,
// such a run exited 0 printing "AP@0.5 0.000".
#include <gtest/gtest.h>

#include <fstream>

#include "process_test_util.hpp"
#include "run_test_util.hpp"

namespace coopsim::jobs::testing {
namespace {

// A manifest over urban_grid's traffic whose CAV selection is `cavs` (YAML flow map).
std::string manifest_with(const std::string& dir, const std::string& cavs) {
  const std::string path = dir + "/unscored.yaml";
  std::ofstream(path) << "name: unscored\nsumocfg: " << COOPSIM_SOURCE_DIR
                      << "/scenarios/urban_grid/urban_grid.sumocfg\n"
                      << "step_length_s: 0.1\nduration_steps: 600\nseed: 42\n"
                      << "cavs: " << cavs << "\nlidar: {preset: vlp32}\n";
  return path;
}

// The error of run_embedded over `cavs`, with summary.json checked on the way.
std::string run_error(const std::string& name, const std::string& cavs) {
  RunConfig c = small_run(name, 229, 5);
  c.scenario = manifest_with(c.out_dir, cavs);
  std::string what = "no error";
  try {
    run_embedded(c);
  } catch (const RunFailed& e) {
    what = e.what();
    EXPECT_EQ(e.summary()["frames_scored"], 0);
  }
  const nlohmann::json s = read_json(c.out_dir + "/summary.json");
  EXPECT_EQ(s["steps"], 5);
  EXPECT_EQ(s["cavs_seen"], 0);
  EXPECT_EQ(s["frames_scored"], 0);
  for (const char* ap : {"ap50", "ap70"}) {
    EXPECT_EQ(s[ap]["defined"], false) << ap;
    EXPECT_EQ(s[ap]["reason"], "no CAV-step scored") << ap;
  }
  EXPECT_EQ("coopsim run: " + s.value("error", std::string()), what);
  return what;
}

}  // namespace

TEST(RunUnscored, CavIdsThatNeverAppearFailNamingThem) {
  const std::string what = run_error("unscored_ids", "{mode: ids, ids: [ghost1, ghost2]}");
  EXPECT_EQ(what.rfind("coopsim run: /", 0), 0u) << what;
  EXPECT_NE(what.find("/unscored.yaml cavs ids ghost1,ghost2 never appeared in SUMO in 5 steps, "
                      "so no CAV-step was scored"),
            std::string::npos)
      << what;
}

TEST(RunUnscored, ZeroCavsFail) {
  const std::string what = run_error("unscored_zero", "{mode: count, count: 0}");
  EXPECT_EQ(what.rfind("coopsim run: no CAVs: ", 0), 0u) << what;
  EXPECT_NE(what.find("/unscored.yaml cavs count 0, so no CAV-step was scored"), std::string::npos)
      << what;
}

TEST(RunUnscored, CliPrintsTheApUndefinedAndExitsOne) {
  const std::string dir = fresh_dir("unscored_cli");
  const std::string manifest = manifest_with(dir, "{mode: ids, ids: [ghost1]}");
  const std::vector<std::string> args = {
      coopsim_bin(), "run",          manifest, "--steps",       "3",     "--azimuth-steps",
      "180",         "--png-frames", "0",      "--no-progress", "--out", dir + "/out"};
  EXPECT_EQ(wait_code(spawn(args, dir + "/run.log")), 1);
  const std::string log = test_support::read_bytes(dir + "/run.log");
  EXPECT_NE(log.find("AP@0.5 undefined (no CAV-step scored), AP@0.7 undefined (no CAV-step "
                     "scored)"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("coopsim: error: coopsim run: " + manifest +
                     " cavs ids ghost1 never appeared in SUMO in 3 steps"),
            std::string::npos)
      << log;
  EXPECT_EQ(read_json(dir + "/out/summary.json")["frames_scored"], 0);
}

}  // namespace coopsim::jobs::testing
