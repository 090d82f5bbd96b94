// The own PCD codec against PCL's reader and writer, both directions.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "coopsim/test_support/clouds.hpp"
#include "coopsim/test_support/pcl_fields.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <fstream>

#include "coopsim/common/error.hpp"
#include "coopsim/dataset/pcd_io.hpp"
#include "coopsim/test_support/temp_dir.hpp"

using namespace coopsim;
using namespace coopsim::dataset;

namespace {

PointCloud sample_cloud() {
  PointCloud c;
  c.push_back(1.5f, -2.25f, 0.125f, 0.75f, SemanticLabel::kVehicle, 42, 7);
  c.push_back(-100.0f, 3.0e-3f, -1.9f, 0.0f, SemanticLabel::kRoad, kNoInstance, 63);
  c.push_back(0.1f, 0.2f, 0.3f, 1.0f, SemanticLabel::kLaneMarking, 2147483647, 0);
  return c;
}

void expect_same(const PointCloud& a, const PointCloud& b) {
  test_support::expect_same_cloud(a, b);
}

}  // namespace

TEST(PcdIo, OwnRoundTripIsExact) {
  test_support::TempDir dir;
  const auto c = sample_cloud();
  write_pcd(dir / "a.pcd", c);
  expect_same(read_pcd(dir / "a.pcd"), c);
  // Larger than the reader's 64 KiB chunk (2427 points of 27 bytes).
  PointCloud big;
  for (int i = 0; i < 10007; ++i)
    big.push_back(0.25f * i, -0.5f * i, 1e-3f * i, (i % 100) / 100.0f, SemanticLabel::kBuilding,
                  i - 5000, static_cast<std::uint16_t>(i % 64));
  write_pcd(dir / "big.pcd", big);
  expect_same(read_pcd(dir / "big.pcd"), big);
}

TEST(PcdIo, PclReadsOurBinaryFile) {
  test_support::TempDir dir;
  const auto c = sample_cloud();
  write_pcd(dir / "a.pcd", c);
  pcl::PCLPointCloud2 pc;
  ASSERT_EQ(pcl::io::loadPCDFile(dir / "a.pcd", pc), 0);
  EXPECT_EQ(pc.width, 3u);
  EXPECT_EQ(pc.height, 1u);
  EXPECT_EQ(pc.point_step, 27u);
  ASSERT_EQ(pc.fields.size(), 8u);
  EXPECT_EQ(pc.fields[4].name, "rgb");
  EXPECT_EQ(pc.fields[4].datatype, pcl::PCLPointField::FLOAT32);
  EXPECT_EQ(pc.fields[5].name, "label");
  EXPECT_EQ(pc.fields[5].datatype, pcl::PCLPointField::UINT8);
  EXPECT_EQ(pc.fields[6].datatype, pcl::PCLPointField::INT32);
  EXPECT_EQ(pc.fields[7].datatype, pcl::PCLPointField::UINT16);
  const std::uint32_t grey[] = {0xBFBFBF, 0x000000, 0xFFFFFF};  // round(255 * {0.75, 0, 1})
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(test_support::pcl_field<float>(pc, "x", i), c.x[i]);
    EXPECT_EQ(test_support::pcl_field<float>(pc, "intensity", i), c.intensity[i]);
    EXPECT_EQ(test_support::pcl_field<std::uint32_t>(pc, "rgb", i), grey[i]);
    EXPECT_EQ(test_support::pcl_field<std::uint8_t>(pc, "label", i), c.label[i]);
    EXPECT_EQ(test_support::pcl_field<std::int32_t>(pc, "instance", i), c.instance[i]);
    EXPECT_EQ(test_support::pcl_field<std::uint16_t>(pc, "ring", i), c.ring[i]);
  }
  // The typed PCL path (what OpenCOOD-like C++ tools use) maps x y z intensity by name.
  pcl::PointCloud<pcl::PointXYZI> typed;
  ASSERT_EQ(pcl::io::loadPCDFile(dir / "a.pcd", typed), 0);
  ASSERT_EQ(typed.size(), 3u);
  EXPECT_EQ(typed[1].x, -100.0f);
  EXPECT_EQ(typed[0].intensity, 0.75f);
  // PCL's colour path unpacks rgb as Open3D does: r = g = b = round(255 * intensity).
  pcl::PointCloud<pcl::PointXYZRGB> coloured;
  ASSERT_EQ(pcl::io::loadPCDFile(dir / "a.pcd", coloured), 0);
  ASSERT_EQ(coloured.size(), 3u);
  EXPECT_EQ(+coloured[0].r, 191);
  EXPECT_EQ(+coloured[0].g, 191);
  EXPECT_EQ(+coloured[0].b, 191);
  EXPECT_EQ(+coloured[1].r, 0);
  EXPECT_EQ(+coloured[2].r, 255);
}

TEST(PcdIo, WeReadPclBinaryAndAscii) {
  test_support::TempDir dir;
  pcl::PointCloud<pcl::PointXYZI> typed;
  for (int i = 0; i < 4; ++i) {
    pcl::PointXYZI p;
    p.x = 0.5f * i;
    p.y = -1.25f * i;
    p.z = 2.0f;
    p.intensity = 0.25f * i;
    typed.push_back(p);
  }
  ASSERT_EQ(pcl::io::savePCDFileBinary(dir / "b.pcd", typed), 0);
  ASSERT_EQ(pcl::io::savePCDFileASCII(dir / "c.pcd", typed), 0);
  for (const char* name : {"b.pcd", "c.pcd"}) {
    const PointCloud c = read_pcd(dir / name);
    ASSERT_EQ(c.size(), 4u) << name;
    for (int i = 0; i < 4; ++i) {
      EXPECT_FLOAT_EQ(c.x[i], 0.5f * i) << name;
      EXPECT_FLOAT_EQ(c.y[i], -1.25f * i) << name;
      EXPECT_FLOAT_EQ(c.intensity[i], 0.25f * i) << name;
      EXPECT_EQ(c.instance[i], kNoInstance);  // absent field -> default
      EXPECT_EQ(c.label[i], 0);
    }
  }
}

TEST(PcdIo, BadFilesNameTheFile) {
  test_support::TempDir dir;
  auto expect_error = [&](const std::string& path, const std::string& what) {
    try {
      read_pcd(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  {
    std::ofstream(dir / "empty.pcd") << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                        "COUNT 1 1 1\nWIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA binary\n";
  }
  expect_error(dir / "empty.pcd", "empty point cloud");
  {
    std::ofstream(dir / "trunc.pcd") << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                        "COUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary\n"
                                        "0123456789ab";
  }
  expect_error(dir / "trunc.pcd", "truncated");
  {
    std::ofstream(dir / "comp.pcd")
        << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
           "COUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary_compressed\n";
  }
  expect_error(dir / "comp.pcd", "binary_compressed");
  expect_error(dir / "missing.pcd", "cannot open");
}

TEST(PcdIo, ForeignValuesOutOfRangeAreErrorsNotCasts) {
  test_support::TempDir dir;
  {
    std::ofstream(dir / "neg.pcd")
        << "VERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F I\n"
           "COUNT 1 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n"
           "1 2 3 -4\n";
  }
  try {
    read_pcd(dir / "neg.pcd");
    FAIL() << "a label of -4 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'label' value out of range"), std::string::npos)
        << e.what();
  }
}

// A forged header ("POINTS 2000000000" in a 1 KB file) is an Error naming the file,
// thrown before anything is allocated. Read in a child whose address space is capped a
// little above what the process already maps: a reader that sizes its arrays from the
// header dies of std::bad_alloc there instead of taking gigabytes from the machine.
namespace {

std::size_t mapped_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

// 0: an Error naming the file and saying the header does not fit; 2: another Error,
// 3: std::bad_alloc, 4: anything else, 5: no error.
int read_in_capped_child(const std::string& path, const std::string& what) {
  const pid_t pid = fork();
  if (pid == 0) {
    const rlim_t cap = mapped_bytes() + (256u << 20);
    const rlimit lim{cap, cap};
    setrlimit(RLIMIT_AS, &lim);
    try {
      read_pcd(path);
      _exit(5);
    } catch (const Error& e) {
      const std::string m = e.what();
      _exit(m.find(path) != std::string::npos && m.find(what) != std::string::npos ? 0 : 2);
    } catch (const std::bad_alloc&) {
      _exit(3);
    } catch (...) {
      _exit(4);
    }
  }
  int status = -1;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

void write_forged(const std::string& path, const std::string& header, std::size_t data_bytes) {
  std::ofstream out(path, std::ios::binary);
  out << header << std::string(data_bytes, '1');
}

}  // namespace

TEST(PcdIo, ForgedPointCountIsAnErrorBeforeAllocating) {
  test_support::TempDir dir;
  const std::string head =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
      "WIDTH 2000000000\nHEIGHT 1\nPOINTS 2000000000\nDATA ";
  write_forged(dir / "binary.pcd", head + "binary\n", 1024);
  EXPECT_EQ(read_in_capped_child(dir / "binary.pcd", "header says 2000000000 points"), 0);
  write_forged(dir / "ascii.pcd", head + "ascii\n", 1024);
  EXPECT_EQ(read_in_capped_child(dir / "ascii.pcd", "header says 2000000000 points"), 0);
  // One field of 2^31 - 1 values: a single point larger than the file.
  write_forged(dir / "count.pcd",
               "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 8\nTYPE F F F\nCOUNT 1 1 2147483647\n"
               "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n",
               1024);
  EXPECT_EQ(read_in_capped_child(dir / "count.pcd", "bytes of data"), 0);
}

TEST(PcdIo, ShapeMustHoldThePoints) {
  test_support::TempDir dir;
  // WIDTH x HEIGHT wraps around 2^64 to 2 (PCL rejects any shape that is not POINTS).
  write_forged(dir / "wrap.pcd",
               "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
               "WIDTH 9223372036854775809\nHEIGHT 2\nPOINTS 2\nDATA binary\n",
               24);
  try {
    read_pcd(dir / "wrap.pcd");
    ADD_FAILURE() << "a WIDTH x HEIGHT that is not POINTS was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(dir / "wrap.pcd"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("but POINTS 2"), std::string::npos) << e.what();
  }
}
