// Degenerate polygons of the lidar scene are skipped, counted and named. Before, the
// scene only counted them (StaticSceneStats::skipped_polygons): run, gen-data and lidar
// lost a zero-area junction or a 2-point building without a word, while sim_bridge's
// static world warned for the buildings it skipped. Now one warning line per scene gives
// the count and each polygon's list, index, id and reason.
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <memory>
#include <sstream>
#include <string>

#include "coopsim/raycast/lidar_scene.hpp"

namespace coopsim::raycast {
namespace {

// Everything spdlog logs while `f` runs.
template <class F>
std::string log_of(F&& f) {
  std::ostringstream log;
  const auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>(
      "test", std::make_shared<spdlog::sinks::ostream_sink_st>(log)));
  f();
  spdlog::set_default_logger(previous);
  return log.str();
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(StaticMeshSkip, SkippedPolygonsAreCountedAndNamedInOneWarning) {
  StaticWorld w;
  w.terrain.enabled = false;
  w.ground.push_back({{{0, 0}, {5, 0}, {5, 5}}, 0.0, SemanticLabel::kRoad, "lane_ok"});
  w.ground.push_back({{{0, 0}, {1, 0}, {2, 0}}, 0.0, SemanticLabel::kRoad, ":J7_0"});  // line
  w.marking_polygons.push_back({{{1, 1}, {1, 1}}, 0.0, SemanticLabel::kLaneMarking});  // 1 point
  Building two_points;
  two_points.footprint = {{10, 10}, {12, 10}};
  two_points.id = "bldg_42";
  w.buildings.push_back(two_points);
  std::size_t skipped = 0, triangles = 0;
  const std::string log = log_of([&] {
    const LidarScene scene(w);
    skipped = scene.stats().skipped_polygons;
    triangles = scene.stats().triangles;
  });
  EXPECT_EQ(skipped, 3u);
  EXPECT_EQ(triangles, 1u);  // only lane_ok
  EXPECT_EQ(count_of(log, "[warning]"), 1u) << log;
  EXPECT_NE(log.find("lidar scene: 3 polygon(s) skipped"), std::string::npos) << log;
  EXPECT_NE(log.find("ground[1] ':J7_0': fewer than 3 distinct non-collinear vertices"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("marking_polygons[0]: fewer than 3"), std::string::npos) << log;
  EXPECT_NE(log.find("buildings[0] 'bldg_42': fewer than 3"), std::string::npos) << log;
  EXPECT_EQ(log.find("lane_ok"), std::string::npos) << "a polygon that was meshed: " << log;
}

TEST(StaticMeshSkip, NoWarningWhenNothingIsSkipped) {
  StaticWorld w;
  w.ground.push_back({{{0, 0}, {5, 0}, {5, 5}}, 0.0, SemanticLabel::kRoad, "lane_ok"});
  const std::string log = log_of([&] { EXPECT_EQ(LidarScene(w).stats().skipped_polygons, 0u); });
  EXPECT_EQ(log.find("[warning]"), std::string::npos) << log;
}

}  // namespace
}  // namespace coopsim::raycast
