// `coopsim lidar` on urban_grid with the real SUMO and Embree: files, label counts,
// the PCL reader, determinism and the error paths.
#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>
#include <nlohmann/json.hpp>

#include "coopsim/dataset/pcd_io.hpp"
#include "coopsim/raycast/cloud_io.hpp"
#include "coopsim/test_support/pcl_fields.hpp"
#include "gen_data_test_util.hpp"

namespace coopsim::cli::test {
namespace {

namespace fs = std::filesystem;

// Step 80 (8 s): all five CAVs of urban_grid have departed (the convoy: at 0..6 s).
class LidarCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_a_ = fresh_dir("lidar_a");
    dir_b_ = fresh_dir("lidar_b");
    for (const auto& d : {dir_a_, dir_b_}) {
      const auto r = run_coopsim("lidar " + urban_grid() + " --step 80 --seed 42 --out " + d);
      ASSERT_EQ(r.rc, 0) << r.output;
    }
    std::ifstream f(fs::path(dir_a_) / "lidar.json");
    json_ = nlohmann::json::parse(f);
  }
  static std::string dir_a_, dir_b_;
  static nlohmann::json json_;
};
std::string LidarCli::dir_a_, LidarCli::dir_b_;
nlohmann::json LidarCli::json_;

TEST_F(LidarCli, OneCloudPerCavWithRoadAndVehiclePoints) {
  ASSERT_EQ(json_["vehicles"].size(), 5u);
  EXPECT_EQ(json_["step"], 80);
  for (const auto& v : json_["vehicles"]) {
    const std::string id = v["vehicle"];
    EXPECT_EQ(id.rfind("cav", 0), 0u) << id;
    EXPECT_TRUE(v["is_cav"].get<bool>());
    const auto& c = v["label_counts"];
    EXPECT_GT(c["road"].get<int>(), 0) << id;
    EXPECT_GT(c["vehicle"].get<int>(), 0) << id;
    EXPECT_EQ(c["none"].get<int>(), 0) << id;  // every return hit a labelled surface
    // 64 x 2048 rays, 10% dropped, some miss: the count is below the ray count and
    // (urban ground everywhere within 120 m) well above half of it.
    const int points = v["points"];
    EXPECT_LT(points, 131072);
    EXPECT_GT(points, 131072 / 2);
    EXPECT_TRUE(fs::exists(fs::path(dir_a_) / v["bev_png"].get<std::string>()));
  }
}

TEST_F(LidarCli, PcdLoadsWithDatasetReaderAndPcl) {
  for (const auto& v : json_["vehicles"]) {
    const auto path = (fs::path(dir_a_) / v["pcd"].get<std::string>()).string();
    const PointCloud ours = dataset::read_pcd(path);
    pcl::PCLPointCloud2 pcl;  // PCL's loader as the reference
    ASSERT_EQ(pcl::io::loadPCDFile(path, pcl), 0) << path;
    ASSERT_EQ(ours.size(), v["points"].get<std::size_t>());
    ASSERT_EQ(std::size_t{pcl.width} * pcl.height, ours.size());
    std::int64_t road = 0, vehicle = 0;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      ASSERT_EQ(ours.x[i], test_support::pcl_field<float>(pcl, "x", i));
      ASSERT_EQ(ours.label[i], test_support::pcl_field<std::uint8_t>(pcl, "label", i));
      ASSERT_EQ(ours.instance[i], test_support::pcl_field<std::int32_t>(pcl, "instance", i));
      road += ours.label[i] == static_cast<std::uint8_t>(SemanticLabel::kRoad);
      vehicle += ours.label[i] == static_cast<std::uint8_t>(SemanticLabel::kVehicle);
      // Vehicle points carry an instance, others none.
      ASSERT_EQ(ours.label[i] == static_cast<std::uint8_t>(SemanticLabel::kVehicle),
                ours.instance[i] != kNoInstance);
    }
    EXPECT_EQ(road, v["label_counts"]["road"].get<std::int64_t>());
    EXPECT_EQ(vehicle, v["label_counts"]["vehicle"].get<std::int64_t>());
  }
}

TEST_F(LidarCli, SameSeedGivesIdenticalFiles) {
  const auto a = tree_bytes(dir_a_), b = tree_bytes(dir_b_);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), 11u);  // 5 pcd + 5 png + lidar.json
  for (const auto& [name, bytes] : a) {
    if (name == "lidar.json") continue;
    EXPECT_TRUE(b.at(name) == bytes) << name;
  }
  std::ifstream f(fs::path(dir_b_) / "lidar.json");
  nlohmann::json jb = nlohmann::json::parse(f), ja = json_;
  ja.erase("timings_s");
  jb.erase("timings_s");
  EXPECT_EQ(ja, jb);
}

TEST(LidarCliErrors, OneNamedVehicleAndClearErrors) {
  const auto dir = fresh_dir("lidar_one");
  auto r = run_coopsim("lidar " + urban_grid() + " --step 60 --vehicle cav2 --out " + dir);
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_TRUE(fs::exists(fs::path(dir) / "cav2.pcd"));
  EXPECT_FALSE(fs::exists(fs::path(dir) / "cav0.pcd"));

  r = run_coopsim("lidar " + urban_grid() + " --step 60 --vehicle no_such_car --out " + dir);
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("unknown vehicle id 'no_such_car' at step 60"), std::string::npos)
      << r.output;

  r = run_coopsim("lidar " + urban_grid() + " --step 601 --out " + dir);
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("beyond the scenario's end (600 steps)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("scenario.yaml"), std::string::npos) << r.output;

  r = run_coopsim("lidar " + urban_grid() + " --out " + dir);  // --step missing
  EXPECT_EQ(r.rc, 2) << r.output;
}

}  // namespace
}  // namespace coopsim::cli::test
