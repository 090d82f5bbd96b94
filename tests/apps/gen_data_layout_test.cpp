// `coopsim gen-data` on urban_grid (real SUMO + Embree): layout, yaml content, masks,
// splits, ground truth and visibility, and the CLI's exit codes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

#include "coopsim/dataset/bev_masks.hpp"
#include "coopsim/dataset/dataset_reader.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "gen_data_test_util.hpp"

namespace coopsim::cli::test {
namespace {

namespace fs = std::filesystem;

// --every 70: steps 70..350 (train), 420, 490 (val), 560 (test); five CAVs each.
class GenDataLayout : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fresh_dir("gen_layout");
    const auto r = run_coopsim("gen-data " + urban_grid() + " --out " + root_ + " --every 70");
    ASSERT_EQ(r.rc, 0) << r.output;
    output_ = r.output;
  }
  static std::string root_, output_;
};
std::string GenDataLayout::root_, GenDataLayout::output_;

TEST_F(GenDataLayout, SplitsFollowTheManifest) {
  const auto manifest = sim_bridge::load_scenario(urban_grid());
  dataset::DatasetReader reader(root_);
  const std::map<std::string, std::vector<int>> expected = {
      {"train", {70, 140, 210, 280, 350}}, {"val", {420, 490}}, {"test", {560}}};
  ASSERT_EQ(reader.splits(), (std::vector<std::string>{"test", "train", "val"}));
  for (const auto& [split, frames] : expected) {
    ASSERT_EQ(reader.scenarios(split), std::vector<std::string>{"urban_grid"});
    const auto cavs = reader.cavs(split, "urban_grid");
    ASSERT_EQ(cavs.size(), 5u) << split;
    for (const auto cav : cavs) {
      EXPECT_EQ(reader.frames(split, "urban_grid", cav), frames) << split << " cav " << cav;
      for (int f : frames) EXPECT_EQ(manifest.split_of(f), split);
    }
  }
}

TEST_F(GenDataLayout, ProtocolAndManifestCarryTheMaskGrid) {
  dataset::DatasetReader reader(root_);
  for (const auto& split : reader.splits()) {
    const auto p = reader.protocol(split, "urban_grid");
    EXPECT_EQ(p.scenario, "urban_grid");
    EXPECT_EQ(p.seed, 42u);
    EXPECT_DOUBLE_EQ(p.step_s, 0.1);
    EXPECT_EQ(p.mask_grid.cols(), 256);
    EXPECT_EQ(p.mask_grid.rows(), 256);
    EXPECT_NEAR(p.mask_grid.cell_m, 0.4, 1e-12);
    EXPECT_NEAR(p.mask_grid.x_max_m, 51.2, 1e-12);
    EXPECT_EQ(p.lidar.channels, 64);
    EXPECT_EQ(p.lidar.points_per_second, 64 * 2048 * 10);
  }
  std::ifstream f(fs::path(root_) / "manifest.json");
  const auto j = nlohmann::json::parse(f);
  EXPECT_EQ(j["seeds"], nlohmann::json::array({42}));
  EXPECT_EQ(j["config"]["mask_grid"]["size_px"], 256);
  EXPECT_DOUBLE_EQ(j["config"]["mask_grid"]["extent_m"].get<double>(), 102.4);
  EXPECT_EQ(j["config"]["every_steps"], 70);
  EXPECT_EQ(j["total_cav_frames"], 40);
  EXPECT_NE(output_.find("frames/s"), std::string::npos);
}

TEST_F(GenDataLayout, FramesLoadWithMasksGroundTruthAndNoEgoPoints) {
  dataset::DatasetReader reader(root_);
  int checked_in_front = 0;
  for (const auto& split : reader.splits()) {
    const auto cavs = reader.cavs(split, "urban_grid");
    for (const int frame : reader.frames(split, "urban_grid", cavs.front())) {
      std::map<std::int64_t, dataset::FrameRecord> recs;
      std::map<std::int64_t, std::map<std::int32_t, std::int64_t>> hits;  // own points
      for (const auto cav : cavs) {
        recs[cav] = reader.load_frame(split, "urban_grid", cav, frame);
        for (auto inst : recs[cav].cloud.instance) {
          if (inst != kNoInstance) ++hits[cav][inst];
        }
        const auto masks = reader.load_masks(split, "urban_grid", cav, frame);
        for (const Image* m : {&masks.road, &masks.lane, &masks.vehicle}) {
          EXPECT_EQ(m->width, 256);
          EXPECT_EQ(m->height, 256);
        }
        EXPECT_GT(dataset::count_set(masks.road), 0u);
      }
      for (const auto& [cav, r] : recs) {
        EXPECT_EQ(r.frame, frame);
        EXPECT_NEAR(r.lidar_pose.z_m - r.ego_pose.z_m, 1.9, 1e-9);
        for (const auto& o : r.objects) {
          EXPECT_NE(o.id, cav) << "the ego is listed as a vehicle";
          EXPECT_LE(std::hypot(o.box.pose.x_m - r.ego_pose.x_m, o.box.pose.y_m - r.ego_pose.y_m),
                    120.0);
          // visible_points is exactly the count of this CAV's own points on it.
          const auto it = hits[cav].find(static_cast<std::int32_t>(o.id));
          EXPECT_EQ(o.visible_points, it == hits[cav].end() ? 0 : it->second) << o.sumo_id;
          // A vehicle right in front (same lane, 4..15 m) is seen.
          const Vec2 e = world_to_ego(r.ego_pose, o.box.pose.x_m, o.box.pose.y_m);
          if (e.x > 4.0 && e.x < 15.0 && std::abs(e.y) < 1.0) {
            EXPECT_GT(o.visible_points, 0) << o.sumo_id << " in front of cav " << cav;
            ++checked_in_front;
          }
        }
        // Own box (from another CAV's ground truth) holds none of its own points.
        for (const auto& [other, ro] : recs) {
          if (other == cav) continue;
          for (const auto& o : ro.objects) {
            if (o.id != cav) continue;
            const double hl = 0.5 * o.box.length_m, hw = 0.5 * o.box.width_m;
            const auto& c = r.cloud;
            for (std::size_t i = 0; i < c.size(); ++i) {
              ASSERT_NE(c.instance[i], cav);
              // Sensor frame: mount 1.9 m above the box centre; above the road by 0.1 m.
              const bool inside = std::abs(c.x[i]) < hl && std::abs(c.y[i]) < hw &&
                                  c.z[i] > -1.9 + 0.1 && c.z[i] < o.box.height_m - 1.9;
              ASSERT_FALSE(inside) << "ego point in cav " << cav << " frame " << frame;
            }
          }
          break;
        }
      }
    }
  }
  EXPECT_GT(checked_in_front, 0) << "no vehicle right in front of any CAV: test saw nothing";
}

// Masks and clouds share one frame (the CAV's lidar frame, bev_grid.hpp's PNG
// orientation): vehicle points fall on vehicle-mask cells, road points on road cells.
TEST_F(GenDataLayout, MasksAlignWithLabelledPoints) {
  dataset::DatasetReader reader(root_);
  const BevGrid grid = reader.protocol("train", "urban_grid").mask_grid;
  std::int64_t veh_total = 0, veh_on = 0, road_total = 0, road_on = 0;
  for (const auto cav : reader.cavs("train", "urban_grid")) {
    for (const int frame : {140, 280}) {
      const auto r = reader.load_frame("train", "urban_grid", cav, frame);
      const auto m = reader.load_masks("train", "urban_grid", cav, frame);
      const auto& c = r.cloud;
      for (std::size_t i = 0; i < c.size(); ++i) {
        int row = 0, col = 0;
        if (!grid.cell_of(c.x[i], c.y[i], row, col)) continue;
        const int img_row = grid.rows() - 1 - row;
        if (c.label[i] == static_cast<std::uint8_t>(SemanticLabel::kVehicle)) {
          // Vehicle points lie ON the box faces, i.e. on the mask's boundary, and a cell
          // is set when its centre is inside: accept the cell or a neighbour.
          ++veh_total;
          bool near = false;
          for (int dr = -1; dr <= 1 && !near; ++dr) {
            for (int dc = -1; dc <= 1 && !near; ++dc) {
              const int rr = img_row + dr, cc = col + dc;
              near = rr >= 0 && rr < grid.rows() && cc >= 0 && cc < grid.cols() &&
                     m.vehicle.at(cc, rr)[0] == 255;
            }
          }
          veh_on += near;
        } else if (c.label[i] == static_cast<std::uint8_t>(SemanticLabel::kRoad)) {
          ++road_total;
          road_on += m.road.at(col, img_row)[0] == 255;
        }
      }
    }
  }
  ASSERT_GT(veh_total, 100);
  ASSERT_GT(road_total, 10000);
  EXPECT_GT(static_cast<double>(veh_on) / veh_total, 0.98) << veh_on << " / " << veh_total;
  EXPECT_GT(static_cast<double>(road_on) / road_total, 0.95) << road_on << " / " << road_total;
}

TEST(GenDataCli, BadScenarioIsExit1NamingTheFileAndBadOptionExit2) {
  const auto dir = fresh_dir("gen_bad");
  auto r = run_coopsim("gen-data /nonexistent/dir/scenario.yaml --out " + dir);
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/dir/scenario.yaml"), std::string::npos) << r.output;
  r = run_coopsim("gen-data " + urban_grid() + " --out " + dir + " --every 0");
  EXPECT_EQ(r.rc, 2) << r.output;
  r = run_coopsim("gen-data " + urban_grid() + " --out " + dir + " --no-such-option");
  EXPECT_EQ(r.rc, 2) << r.output;
  r = run_coopsim("gen-data " + urban_grid());  // --out missing
  EXPECT_EQ(r.rc, 2) << r.output;
}

}  // namespace
}  // namespace coopsim::cli::test
