// The rgb field of the own PCD codec: the grey copy of intensity the writer packs for
// Open3D (bytes on disk), the intensity field read back exactly whatever the colour
// says, files of the former layout (no rgb), and files with a colour but no intensity
// (Open3D's and OPV2V's layout: x y z rgb) read with intensity = red / 255.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>

#include "coopsim/common/error.hpp"
#include "coopsim/dataset/pcd_io.hpp"
#include "coopsim/test_support/clouds.hpp"
#include "coopsim/test_support/files.hpp"
#include "coopsim/test_support/temp_dir.hpp"

using namespace coopsim;
using namespace coopsim::dataset;

namespace {

std::string header(const std::string& fields, const std::string& size, const std::string& type,
                   const std::string& count, int points, const std::string& data) {
  return "VERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type + "\nCOUNT " +
         count + "\nWIDTH " + std::to_string(points) + "\nHEIGHT 1\nPOINTS " +
         std::to_string(points) + "\nDATA " + data + "\n";
}

template <class T>
void put(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);
}

float bits_as_float(std::uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

}  // namespace

TEST(PcdRgb, WriterPacksRoundedGreyAndKeepsIntensityExact) {
  test_support::TempDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // intensity -> the byte r = g = b must hold: round(clamp(v, 0, 1) * 255), NaN -> 0.
  const std::pair<float, int> cases[] = {
      {0.0f, 0},       {1.0f, 255},         {0.75f, 191},        {0.5f, 128}, {0.4f / 255, 0},
      {0.6f / 255, 1}, {254.4f / 255, 254}, {254.6f / 255, 255}, {1.5f, 255}, {-0.25f, 0},
      {nan, 0}};
  PointCloud c;
  for (const auto& [v, byte] : cases) c.push_back(1, 2, 3, v, SemanticLabel::kRoad, 7, 9);
  write_pcd(dir / "g.pcd", c);

  const std::string file = test_support::read_bytes(dir / "g.pcd");
  const std::size_t body = file.find("DATA binary\n") + 12;
  ASSERT_EQ(file.size() - body, c.size() * 27);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto* rgb = reinterpret_cast<const std::uint8_t*>(file.data() + body + i * 27 + 16);
    const int byte = cases[i].second;
    EXPECT_EQ(rgb[0], byte) << "intensity " << cases[i].first;  // b
    EXPECT_EQ(rgb[1], byte) << "intensity " << cases[i].first;  // g
    EXPECT_EQ(rgb[2], byte) << "intensity " << cases[i].first;  // r
    EXPECT_EQ(rgb[3], 0);
  }
  const PointCloud back = read_pcd(dir / "g.pcd");
  ASSERT_EQ(back.size(), c.size());
  for (std::size_t i = 0; i + 1 < c.size(); ++i) EXPECT_EQ(back.intensity[i], c.intensity[i]);
  EXPECT_TRUE(std::isnan(back.intensity.back()));
  EXPECT_EQ(back.label, c.label);
  EXPECT_EQ(back.instance, c.instance);
  EXPECT_EQ(back.ring, c.ring);
}

TEST(PcdRgb, FormerLayoutWithoutRgbStillReads) {
  test_support::TempDir dir;
  std::string s = header("x y z intensity label instance ring", "4 4 4 4 1 4 2", "F F F F U I U",
                         "1 1 1 1 1 1 1", 2, "binary");
  PointCloud want;
  want.push_back(1.5f, -2.25f, 0.125f, 0.75f, SemanticLabel::kVehicle, 42, 7);
  want.push_back(-100.0f, 3.0e-3f, -1.9f, 0.3f, SemanticLabel::kRoad, kNoInstance, 63);
  for (std::size_t i = 0; i < want.size(); ++i) {
    put(s, want.x[i]);
    put(s, want.y[i]);
    put(s, want.z[i]);
    put(s, want.intensity[i]);
    put(s, want.label[i]);
    put(s, want.instance[i]);
    put(s, want.ring[i]);
  }
  std::ofstream(dir / "old.pcd", std::ios::binary) << s;
  test_support::expect_same_cloud(read_pcd(dir / "old.pcd"), want);
}

TEST(PcdRgb, WithoutIntensityTheRedChannelIsIntensity) {
  test_support::TempDir dir;
  // Colours 0x00RRGGBB with distinct channels: only red may count.
  const std::uint32_t colours[] = {0x00BF0000, 0x00000000, 0x00FF1234, 0x004D0000};
  const float want[] = {191 / 255.0f, 0.0f, 1.0f, 77 / 255.0f};
  // Open3D's binary writer: x y z rgb, all F 4.
  std::string bin = header("x y z rgb", "4 4 4 4", "F F F F", "1 1 1 1", 4, "binary");
  // OPV2V's files (Open3D's ascii writer): rgb as the float with those bits, %.10g.
  std::string asc = header("x y z rgb", "4 4 4 4", "F F F F", "1 1 1 1", 4, "ascii");
  // An rgba field of integers, after an extra field.
  std::string rgba = header("x y z ring rgba", "4 4 4 2 4", "F F F U U", "1 1 1 1 1", 4, "ascii");
  for (int i = 0; i < 4; ++i) {
    put(bin, 0.5f * i);
    put(bin, -1.0f * i);
    put(bin, 2.0f);
    put(bin, colours[i]);
    char line[128];
    std::snprintf(line, sizeof line, "%.10g %.10g 2 %.10g\n", 0.5 * i, -1.0 * i,
                  static_cast<double>(bits_as_float(colours[i])));
    asc += line;
    rgba += std::to_string(0.5 * i) + " " + std::to_string(-1.0 * i) + " 2 3 " +
            std::to_string(colours[i]) + "\n";
  }
  std::ofstream(dir / "bin.pcd", std::ios::binary) << bin;
  std::ofstream(dir / "asc.pcd") << asc;
  std::ofstream(dir / "rgba.pcd") << rgba;
  for (const char* name : {"bin.pcd", "asc.pcd", "rgba.pcd"}) {
    const PointCloud c = read_pcd(dir / name);
    ASSERT_EQ(c.size(), 4u) << name;
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(c.x[i], 0.5f * i) << name;
      EXPECT_EQ(c.y[i], -1.0f * i) << name;
      EXPECT_EQ(c.intensity[i], want[i]) << name << " point " << i;
    }
  }
}

TEST(PcdRgb, AsciiColourNoFieldCanHoldIsAnError) {
  test_support::TempDir dir;
  std::ofstream(dir / "big.pcd") << header("x y z rgb", "4 4 4 4", "F F F U", "1 1 1 1", 1, "ascii")
                                 << "1 2 3 1e20\n";
  try {
    read_pcd(dir / "big.pcd");
    FAIL() << "an rgb of 1e20 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'rgb' value out of range"), std::string::npos)
        << e.what();
  }
}
