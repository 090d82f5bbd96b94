// Checkpoints are refused over their 1 GiB cap before torch opens them, naming the file
// and the cap. Before, torch's reader opened any size (a 2 GiB sparse file failed only
// on its missing zip directory, and the records' sizes were trusted for allocation).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "coopsim/common/error.hpp"
#include "coopsim/core_model/model.hpp"
#include "coopsim/test_support/temp_dir.hpp"
#include "synthetic.hpp"

using namespace coopsim;
using namespace coopsim::core_model;

TEST(CheckpointSizeCap, FileOverTheCapIsRefusedNamingFileAndCap) {
  const std::string dir = test_support::fresh_dir("core_model", "checkpoint_cap");
  const std::string path = dir + "/huge.pt";
  std::ofstream(path) << "PK";
  ASSERT_EQ(::truncate(path.c_str(), (off_t(1) << 30) + 1), 0);  // sparse
  CoreModel model(synth::small_config(Method::kCore));
  try {
    model.load(path);
    FAIL() << "a checkpoint over 1 GiB was opened";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": checkpoint of 1073741825 bytes is over the limit of 1024 MiB", 0),
              0u)
        << msg;
  }
  std::filesystem::remove(path);
}
