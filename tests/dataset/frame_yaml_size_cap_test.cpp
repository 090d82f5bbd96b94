// A dataset is outside input: a frame's yaml over its 16 MiB cap is refused before it
// is read whole, naming the file and the cap. Before, it was read into memory and
// parsed whatever its size.
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "coopsim/common/error.hpp"
#include "coopsim/dataset/dataset_reader.hpp"
#include "coopsim/dataset/layout.hpp"
#include "coopsim/test_support/synthetic_dataset.hpp"
#include "coopsim/test_support/temp_dir.hpp"

using namespace coopsim;
using namespace coopsim::dataset;

TEST(FrameYamlSizeCap, OversizedFrameYamlIsRefusedNamingFileAndCap) {
  test_support::TempDir dir;
  SyntheticSpec spec;
  spec.num_cavs = 1;
  write_synthetic_dataset(dir.str(), spec);
  const std::string yaml = frame_file(dir.str(), "test", "synthetic", 0, 1, ".yaml");
  ASSERT_EQ(::truncate(yaml.c_str(), (16 << 20) + 1), 0);  // sparse
  DatasetReader reader(dir.str());
  try {
    reader.load_frame("test", "synthetic", 0, 1);
    FAIL() << "a 16 MiB + 1 frame yaml was read";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  yaml + ": frame YAML of 16777217 bytes is over the limit of 16 MiB", 0),
              0u)
        << e.what();
  }
  EXPECT_EQ(reader.load_frame("test", "synthetic", 0, 0).frame, 0);  // the others still load
}
