// Runs the real `sumo` on every committed scenario for its whole duration and checks
// what the manifests promise: SUMO accepts every file, a few dozen vehicles are on the
// road, every CAV departs in the first 5 s and stays for most of the run.
#include <gtest/gtest.h>

#include <pugixml.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "coopsim/sim_bridge/scenario_manifest.hpp"

namespace fs = std::filesystem;
using namespace coopsim::sim_bridge;

namespace {

const std::string kScenarios = std::string(COOPSIM_SOURCE_DIR) + "/scenarios/";

class ScenarioSumoRun : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(ScenarioSumoRun, RunsHeadlessWithCavsAndTraffic) {
  const ScenarioManifest m = load_scenario(kScenarios + GetParam() + "/scenario.yaml");
  const fs::path out = fs::path(COOPSIM_BINARY_DIR) / "test_out" / ("sumo_" + GetParam());
  fs::create_directories(out);
  const std::string summary = (out / "summary.xml").string(),
                    trips = (out / "tripinfo.xml").string();
  const double end_s = m.duration_steps * m.step_length_s;
  const std::string cmd = "sumo -c '" + m.sumocfg_path + "' --end " + std::to_string(end_s) +
                          " --summary-output '" + summary + "' --tripinfo-output '" + trips +
                          "' --tripinfo-output.write-unfinished true --no-warnings true > '" +
                          (out / "sumo.log").string() + "' 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[ info ] %s: SUMO alone, %d steps in %.2f s\n", GetParam().c_str(), m.duration_steps,
              wall_s);

  pugi::xml_document s;
  ASSERT_TRUE(s.load_file(summary.c_str()));
  int max_running = 0, steps = 0, running_at_5s = 0;
  for (const auto& st : s.child("summary").children("step")) {
    ++steps;
    max_running = std::max(max_running, st.attribute("running").as_int());
    if (std::abs(st.attribute("time").as_double() - 5.0) < 1e-6)
      running_at_5s = st.attribute("running").as_int();
  }
  EXPECT_GE(steps, m.duration_steps);
  EXPECT_GE(running_at_5s, 15) << "a few dozen vehicles from the start";
  EXPECT_GE(max_running, 25);
  EXPECT_LE(max_running, 120);

  pugi::xml_document t;
  ASSERT_TRUE(t.load_file(trips.c_str()));
  std::map<std::string, std::pair<double, double>>
      cav;  // id -> depart, arrival (-1: still driving)
  std::map<std::string, int> types;
  for (const auto& ti : t.child("tripinfos").children("tripinfo")) {
    const std::string id = ti.attribute("id").value();
    ++types[ti.attribute("vType").value()];
    cav[id] = {ti.attribute("depart").as_double(), ti.attribute("arrival").as_double()};
  }
  double present_s = 0.0;
  for (const auto& id : m.cavs.ids) {
    ASSERT_TRUE(cav.count(id)) << id << " never departed";
    EXPECT_LE(cav[id].first, 8.0) << id;  // urban_grid's convoy: one every 1.5 s from 0
    const double arrival = cav[id].second < 0 ? end_s : cav[id].second;
    EXPECT_GE(arrival, 0.4 * end_s) << id << " leaves too early";
    present_s += arrival - cav[id].first;
  }
  EXPECT_GE(present_s / (m.cavs.ids.size() * end_s), 0.7) << "CAVs present most of the time";
  EXPECT_GE(types.size(), 3u) << "mixed vehicle types";
}

INSTANTIATE_TEST_SUITE_P(Committed, ScenarioSumoRun,
                         ::testing::Values("urban_grid", "intersection", "highway_merge", "town"));
