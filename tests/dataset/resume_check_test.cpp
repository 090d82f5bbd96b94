// check_same_generation: a dataset root made with other settings is refused, naming each
// differing key with both values; the same settings (or only another frame count) pass.
#include <gtest/gtest.h>

#include <filesystem>

#include "coopsim/common/error.hpp"
#include "coopsim/dataset/dataset_writer.hpp"
#include "coopsim/dataset/resume_check.hpp"
#include "coopsim/test_support/temp_dir.hpp"

using namespace coopsim;
using namespace coopsim::dataset;

namespace {

ScenarioProtocol protocol_with_seed(std::uint64_t seed) {
  ScenarioProtocol p;
  p.scenario = "urban_grid";
  p.sumo_config = "scenarios/urban_grid/scenario.yaml";
  p.seed = seed;
  return p;
}

std::string config_with(std::uint64_t seed, int every, int max_frames) {
  return "{\"seed\": " + std::to_string(seed) + ", \"every_steps\": " + std::to_string(every) +
         ", \"max_frames\": " + std::to_string(max_frames) + ", \"mask_grid\": {\"size_px\": 256}}";
}

// A root as a finished gen-data leaves it: data_protocol.yaml and manifest.json.
void make_root(const std::string& root, std::uint64_t seed, int every, bool with_manifest) {
  DatasetWriter(root).write_protocol("train", protocol_with_seed(seed));
  if (!with_manifest) return;
  ManifestInfo info;
  info.seeds = {seed};
  info.config_json = config_with(seed, every, 10);
  write_manifest(root, info);
}

std::string error_of(const std::string& root, const ScenarioProtocol& p, const std::string& cfg) {
  try {
    check_same_generation(root, p, cfg, {"max_frames"});
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ResumeCheck, SameSettingsAndOtherFrameCountsResume) {
  test_support::TempDir dir;
  EXPECT_EQ(error_of(dir / "new", protocol_with_seed(8), config_with(8, 5, 10)), "");
  make_root(dir / "d", 8, 5, true);
  EXPECT_EQ(error_of(dir / "d", protocol_with_seed(8), config_with(8, 5, 10)), "");
  EXPECT_EQ(error_of(dir / "d", protocol_with_seed(8), config_with(8, 5, 40)), "");
}

TEST(ResumeCheck, OtherSeedOrSamplingIsRefusedNamingKeysAndValues) {
  test_support::TempDir dir;
  make_root(dir / "d", 8, 5, true);
  const std::string e = error_of(dir / "d", protocol_with_seed(7), config_with(7, 20, 10));
  EXPECT_NE(e.find(dir / "d"), std::string::npos) << e;
  EXPECT_NE(e.find("seed: 8 in train/urban_grid/data_protocol.yaml, now 7"), std::string::npos)
      << e;
  EXPECT_NE(e.find("seed: 8 in manifest.json, now 7"), std::string::npos) << e;
  EXPECT_NE(e.find("every_steps: 5 in manifest.json, now 20"), std::string::npos) << e;
  EXPECT_EQ(e.find("max_frames"), std::string::npos) << e;
}

TEST(ResumeCheck, KilledRunWithoutManifestIsCheckedByItsProtocol) {
  test_support::TempDir dir;
  make_root(dir / "d", 8, 5, false);
  ScenarioProtocol p = protocol_with_seed(8);
  p.lidar.channels = 32;
  const std::string e = error_of(dir / "d", p, config_with(8, 5, 10));
  EXPECT_NE(e.find("lidar.channels: 64 in train/urban_grid/data_protocol.yaml, now 32"),
            std::string::npos)
      << e;
}

TEST(ResumeCheck, AnotherScenarioIsRefused) {
  test_support::TempDir dir;
  make_root(dir / "d", 8, 5, false);
  ScenarioProtocol p = protocol_with_seed(8);
  p.scenario = "intersection";
  const std::string e = error_of(dir / "d", p, config_with(8, 5, 10));
  EXPECT_NE(e.find("scenario: urban_grid in train/urban_grid, now intersection"), std::string::npos)
      << e;
}
