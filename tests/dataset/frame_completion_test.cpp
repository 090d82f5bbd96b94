// Atomic frames and clear errors: a half-written frame is never read as whole, and a
// bad yaml names the file and the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "coopsim/common/error.hpp"
#include "coopsim/dataset/dataset_reader.hpp"
#include "coopsim/dataset/dataset_writer.hpp"
#include "coopsim/dataset/layout.hpp"
#include "coopsim/test_support/synthetic_dataset.hpp"
#include "coopsim/test_support/temp_dir.hpp"

using namespace coopsim;
using namespace coopsim::dataset;
namespace fs = std::filesystem;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "<no error>";
}

std::string read_all(const std::string& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST(FrameCompletion, MissingMarkerMeansIncomplete) {
  test_support::TempDir dir;
  SyntheticSpec spec;
  spec.num_cavs = 1;
  write_synthetic_dataset(dir.str(), spec);
  const std::string root = dir.str();
  EXPECT_TRUE(is_frame_complete(root, "test", "synthetic", 0, 1));
  // A writer killed before the yaml rename leaves the cloud and a yaml.tmp.
  const std::string yaml = frame_file(root, "test", "synthetic", 0, 1, ".yaml");
  fs::rename(yaml, yaml + ".tmp");
  EXPECT_FALSE(is_frame_complete(root, "test", "synthetic", 0, 1));
  DatasetReader reader(root);
  EXPECT_EQ(reader.frames("test", "synthetic", 0), (std::vector<int>{0, 2}));
  EXPECT_EQ(reader.incomplete_frames("test", "synthetic", 0), std::vector<int>{1});
  const std::string msg = error_of([&] { reader.load_frame("test", "synthetic", 0, 1); });
  EXPECT_NE(msg.find(yaml), std::string::npos) << msg;
  EXPECT_NE(msg.find("incomplete"), std::string::npos) << msg;
  // Resuming rewrites the frame and leaves no temporary behind.
  DatasetWriter writer(root);
  writer.write_frame("test", "synthetic", make_synthetic_frames(spec)[1].record);
  EXPECT_TRUE(writer.is_frame_complete("test", "synthetic", 0, 1));
  fs::remove(yaml + ".tmp");
  for (const auto& e : fs::directory_iterator(cav_dir(root, "test", "synthetic", 0)))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  EXPECT_TRUE(reader.incomplete_frames("test", "synthetic", 0).empty());
}

TEST(FrameCompletion, EmptyCloudIsRejectedAndLeavesNothing) {
  test_support::TempDir dir;
  DatasetWriter writer(dir.str());
  FrameRecord r = make_synthetic_frames(SyntheticSpec{})[0].record;
  r.cloud.clear();
  const std::string msg = error_of([&] { writer.write_frame("test", "s", r); });
  EXPECT_NE(msg.find("empty point cloud"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(frame_file(dir.str(), "test", "s", 0, 0, ".pcd")));
}

TEST(FrameCompletion, MissingKeysNameFileAndKey) {
  test_support::TempDir dir;
  SyntheticSpec spec;
  spec.num_cavs = 1;
  spec.num_frames = 1;
  write_synthetic_dataset(dir.str(), spec);
  DatasetReader reader(dir.str());
  const std::string yaml = frame_file(dir.str(), "test", "synthetic", 0, 0, ".yaml");
  const std::string original = read_all(yaml);

  auto with_text = [&](const std::string& text) {
    std::ofstream(yaml, std::ios::trunc) << text;
    return error_of([&] { reader.load_frame("test", "synthetic", 0, 0, false); });
  };
  // Drop the lidar_pose line.
  std::string msg =
      with_text(std::regex_replace(original, std::regex("lidar_pose:[^\\n]*\\n"), ""));
  EXPECT_NE(msg.find(yaml + ": lidar_pose"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing required key"), std::string::npos) << msg;
  // Drop vehicle 100's extent.
  const auto pos = original.find("100:");
  ASSERT_NE(pos, std::string::npos);
  std::string text = original;
  const auto ext = text.rfind('\n', text.find("extent:", pos)) + 1;  // start of that line
  text.erase(ext, text.find('\n', ext) - ext + 1);
  msg = with_text(text);
  EXPECT_NE(msg.find(yaml + ": vehicles.100.extent"), std::string::npos) << msg;
  // A pose with 5 numbers.
  msg = with_text(
      std::regex_replace(original, std::regex("true_ego_pos: \\[[^,]*,"), "true_ego_pos: ["));
  EXPECT_NE(msg.find("true_ego_pos"), std::string::npos) << msg;
  EXPECT_NE(msg.find("list of 6 numbers"), std::string::npos) << msg;

  // Missing mask and missing protocol name their files.
  std::ofstream(yaml, std::ios::trunc) << original;
  const std::string png = frame_file(dir.str(), "test", "synthetic", 0, 0, "_lane.png");
  fs::remove(png);
  msg = error_of([&] { reader.load_masks("test", "synthetic", 0, 0); });
  EXPECT_NE(msg.find(png), std::string::npos) << msg;
  EXPECT_NE(error_of([] { DatasetReader("/nonexistent/coopsim"); }).find("/nonexistent/coopsim"),
            std::string::npos);
}
