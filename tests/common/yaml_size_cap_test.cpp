// YamlReader::load_file refuses a file over its 16 MiB cap before reading it, naming the
// file and the cap. Before, yaml-cpp read any size whole (a 20 MiB sparse file was read
// and reported as a syntax error at line 1; a large valid one was parsed into memory).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "coopsim/common/error.hpp"
#include "coopsim/common/yaml_config.hpp"
#include "coopsim/test_support/temp_dir.hpp"

using namespace coopsim;

TEST(YamlSizeCap, FileOverTheCapIsRefusedNamingFileAndCap) {
  test_support::TempDir dir;
  const std::string path = dir / "huge.yaml";
  std::ofstream(path) << "name: x\n";
  ASSERT_EQ(::truncate(path.c_str(), (16 << 20) + 1), 0);  // sparse: no disk, no memory
  try {
    YamlReader::load_file(path);
    FAIL() << "a YAML file over 16 MiB was read";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": YAML file of 16777217 bytes is over the limit of 16 MiB", 0), 0u)
        << msg;
  }
}

TEST(YamlSizeCap, FileUnderTheCapIsStillRead) {
  test_support::TempDir dir;
  const std::string path = dir / "padded.yaml";
  std::ofstream(path) << "name: x\n#";  // a comment padded with NULs would not parse: spaces
  std::filesystem::resize_file(path, 1 << 20);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(9);
    f << std::string((1 << 20) - 9, ' ');
  }
  std::string name;
  YamlReader r = YamlReader::load_file(path);
  r.require("name", name);
  EXPECT_EQ(name, "x");
}
