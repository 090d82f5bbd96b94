// SUMO XML files are read whole; a file over the 512 MiB cap (plain, or a gzip one that
// inflates past it) is refused naming the file and the cap. Before, the reader sized
// its buffer from the file (a 1.5 GiB sparse net under `ulimit -v 1200000` ended as
// "out of memory while running `coopsim world render`", naming no file) and a gzip
// file grew by doubling without any bound.
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <fstream>
#include <string>
#include <vector>

#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/net_model.hpp"
#include "coopsim/sim_bridge/poly_model.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::sim_bridge {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(XmlSizeCap, PlainNetOverTheCapIsRefusedBeforeReading) {
  test_support::TempDir dir;
  const std::string path = dir / "huge.net.xml";
  std::ofstream(path) << "<net>";
  ASSERT_EQ(::truncate(path.c_str(), (off_t(512) << 20) + 1), 0);  // sparse
  const std::string msg = error_of([&] { read_net(path); });
  EXPECT_EQ(msg.rfind(path + ": XML file of 536870913 bytes is over the limit of 512 MiB", 0), 0u)
      << msg;
}

TEST(XmlSizeCap, PolyOverTheCapIsRefusedBeforeReading) {
  test_support::TempDir dir;
  const std::string path = dir / "huge.poly.xml";
  std::ofstream(path) << "<additional>";
  ASSERT_EQ(::truncate(path.c_str(), off_t(2) << 30), 0);  // sparse
  const std::string msg = error_of([&] { read_polygons(path); });
  EXPECT_NE(msg.find(path + ": XML file of 2147483648 bytes is over the limit of 512 MiB"),
            std::string::npos)
      << msg;
}

// 520 MiB of spaces inside a tiny gzip file: the cap holds on what it inflates to.
TEST(XmlSizeCap, GzipInflatingPastTheCapIsRefused) {
  test_support::TempDir dir;
  const std::string path = dir / "bomb.net.xml.gz";
  gzFile gz = gzopen(path.c_str(), "wb1");
  ASSERT_NE(gz, nullptr);
  gzputs(gz, "<net>");
  const std::vector<char> spaces(1 << 20, ' ');
  for (int mib = 0; mib < 520; ++mib)
    ASSERT_EQ(gzwrite(gz, spaces.data(), static_cast<unsigned>(spaces.size())),
              static_cast<int>(spaces.size()));
  gzclose(gz);
  const std::string msg = error_of([&] { read_net(path); });
  EXPECT_EQ(msg, path + ": inflates to more than the limit of 512 MiB for an XML file (refused)")
      << msg;
}

}  // namespace
}  // namespace coopsim::sim_bridge
