// OpenCOOD's loader on coopsim's frames, with Debian's python3-open3d (0.16): a frame
// the DatasetWriter wrote, loaded as OpenCOOD's pcd_utils.pcd_to_np loads it (legacy
// o3d.io.read_point_cloud, intensity = colours[:, 0]; tests/dataset/open3d_read.py),
// gives the points exactly and the intensity to within 0.5/255; and a file written as
// OPV2V's were (Open3D, ascii, colour (intensity, 0, 0)) reads back in coopsim.
// Without python3-open3d these tests fail and name the package (scripts/install.sh
// installs it): they are the interop check, not an optional extra.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "coopsim/dataset/dataset_writer.hpp"
#include "coopsim/dataset/layout.hpp"
#include "coopsim/dataset/pcd_io.hpp"
#include "coopsim/test_support/files.hpp"
#include "coopsim/test_support/paths.hpp"
#include "coopsim/test_support/synthetic_dataset.hpp"
#include "coopsim/test_support/temp_dir.hpp"

using namespace coopsim;
using namespace coopsim::dataset;

namespace {

// Debian's interpreter, the one python3-open3d installs for: a `python3` earlier on PATH
// (pyenv, a venv) does not see /usr/lib/python3/dist-packages.
constexpr const char* kPython = "/usr/bin/python3";

// open3d_read.py <mode> <a> <b>; success, or a failure with the script's output (and
// the package to install when open3d is missing: exit 3).
testing::AssertionResult open3d_script(const std::string& mode, const std::string& a,
                                       const std::string& b) {
  const std::string cmd = std::string(kPython) + " '" + test_support::source_dir() +
                          "/tests/dataset/open3d_read.py' " + mode + " '" + a + "' '" + b +
                          "' 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return testing::AssertionFailure() << "cannot run " << cmd;
  std::string output;
  char buf[4096];
  for (std::size_t got; (got = std::fread(buf, 1, sizeof buf, p)) > 0;) output.append(buf, got);
  const int status = pclose(p);
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (rc == 0) return testing::AssertionSuccess();
  if (rc == 3 || rc == 127)
    return testing::AssertionFailure()
           << "python3-open3d is not installed: `apt-get install python3-open3d` (or run "
              "scripts/install.sh); "
           << kPython << " said: " << output;
  return testing::AssertionFailure() << cmd << " exited " << rc << ":\n" << output;
}

// Open3D's 8-bit colour of an intensity, round(clamp(v, 0, 1) * 255) as its writer
// rounds (utility::ColorToUint8), and the channel its reader gives, byte / 255
// (ColorToDouble) as float32 like pcd_to_np's result.
double open3d_byte(float v) {
  return std::round(std::min(1.0, std::max(0.0, double{v})) * 255.0);
}
float open3d_channel(float v) {
  return static_cast<float>(open3d_byte(v) / 255.0);
}

// A synthetic frame whose intensities are the lidar's exp(-0.004 d), plus points on the
// 8-bit colour's rounding edges.
FrameRecord frame_with_real_intensities() {
  SyntheticSpec spec;
  spec.num_frames = 1;
  FrameRecord r = make_synthetic_frames(spec).front().record;
  PointCloud& c = r.cloud;
  for (std::size_t i = 0; i < c.size(); ++i)
    c.intensity[i] = static_cast<float>(std::exp(-0.004 * std::hypot(c.x[i], c.y[i], c.z[i])));
  for (const float v : {0.0f, 1.0f, 0.5f / 255, 1.5f / 255, 127.5f / 255, 254.5f / 255})
    c.push_back(3.0f, -4.0f, -1.5f, v, SemanticLabel::kRoad, kNoInstance, 5);
  return r;
}

}  // namespace

TEST(PcdOpen3d, OpenCoodLoaderReadsAWrittenFrame) {
  test_support::TempDir dir;
  const FrameRecord r = frame_with_real_intensities();
  DatasetWriter(dir.str()).write_frame("test", "synthetic", r);
  const std::string pcd = frame_file(dir.str(), "test", "synthetic", r.cav_id, r.frame, ".pcd");
  ASSERT_TRUE(open3d_script("read", pcd, dir / "o3d.json"));

  const nlohmann::json j = test_support::read_json(dir / "o3d.json");
  EXPECT_EQ(j["open3d"].get<std::string>().substr(0, 4), "0.16");
  EXPECT_TRUE(j["has_colors"].get<bool>());
  const PointCloud& c = r.cloud;
  ASSERT_EQ(j["n"].get<std::size_t>(), c.size());
  ASSERT_EQ(j["points"].size(), c.size());
  ASSERT_EQ(j["intensity"].size(), c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto& p = j["points"][i];
    EXPECT_EQ(p[0].get<float>(), c.x[i]) << "point " << i;
    EXPECT_EQ(p[1].get<float>(), c.y[i]) << "point " << i;
    EXPECT_EQ(p[2].get<float>(), c.z[i]) << "point " << i;
    const float got = j["intensity"][i].get<float>();
    EXPECT_LE(std::abs(got - c.intensity[i]), 0.5f / 255 + 1e-6f) << "point " << i;
    EXPECT_EQ(got, open3d_channel(c.intensity[i])) << "point " << i;
  }
}

TEST(PcdOpen3d, WithoutRgbOpenCoodsLoaderFails) {
  // Why the rgb field is there: the former layout (no rgb) loads in Open3D with no
  // colours, and pcd_to_np's hstack of N points with 0 intensities raises.
  test_support::TempDir dir;
  {
    std::ofstream f(dir / "old.pcd", std::ios::binary);
    f << "VERSION 0.7\nFIELDS x y z intensity label instance ring\nSIZE 4 4 4 4 1 4 2\n"
         "TYPE F F F F U I U\nCOUNT 1 1 1 1 1 1 1\nWIDTH 1\nHEIGHT 1\n"
         "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA binary\n";
    f << std::string(23, '\0');
  }
  const auto result = open3d_script("read", dir / "old.pcd", dir / "o3d.json");
  ASSERT_FALSE(result);
  EXPECT_NE(std::string(result.message()).find("ValueError"), std::string::npos)
      << result.message();
}

TEST(PcdOpen3d, WeReadAFileWrittenAsOpv2vs) {
  test_support::TempDir dir;
  const PointCloud c = frame_with_real_intensities().cloud;
  nlohmann::json in = {{"points", nlohmann::json::array()}, {"intensity", c.intensity}};
  for (std::size_t i = 0; i < c.size(); ++i) in["points"].push_back({c.x[i], c.y[i], c.z[i]});
  std::ofstream(dir / "in.json") << in.dump();
  ASSERT_TRUE(open3d_script("write_opv2v", dir / "in.json", dir / "opv2v.pcd"));
  const std::string text = test_support::read_bytes(dir / "opv2v.pcd");
  EXPECT_NE(text.find("FIELDS x y z rgb\n"), std::string::npos) << text.substr(0, 300);
  EXPECT_NE(text.find("DATA ascii\n"), std::string::npos) << text.substr(0, 300);

  const PointCloud back = read_pcd(dir / "opv2v.pcd");
  ASSERT_EQ(back.size(), c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(back.x[i], c.x[i]) << "point " << i;  // %.10g of a float comes back exact
    EXPECT_EQ(back.y[i], c.y[i]) << "point " << i;
    EXPECT_EQ(back.z[i], c.z[i]) << "point " << i;
    EXPECT_EQ(back.intensity[i], static_cast<float>(open3d_byte(c.intensity[i])) / 255.0f)
        << "point " << i;
    EXPECT_EQ(back.label[i], static_cast<std::uint8_t>(SemanticLabel::kNone));
    EXPECT_EQ(back.instance[i], kNoInstance);
  }
}
