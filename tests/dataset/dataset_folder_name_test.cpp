// The scenario manifest's `name` becomes a dataset folder (DIR/<split>/<name>/...). It is
// anybody's string: before, a name with "/" and ".." was joined as it was, so
// "../../escaped/x" wrote the protocol and the frames two levels above the dataset root.
// Now it is one safe path component (common/safe_name.hpp): everything stays under the
// root, the reader finds the frames under that folder, and a resume with the same name
// is not taken for another scenario.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "coopsim/common/safe_name.hpp"
#include "coopsim/dataset/dataset_reader.hpp"
#include "coopsim/dataset/dataset_writer.hpp"
#include "coopsim/dataset/resume_check.hpp"
#include "coopsim/test_support/synthetic_dataset.hpp"
#include "coopsim/test_support/temp_dir.hpp"

using namespace coopsim;
using namespace coopsim::dataset;
namespace fs = std::filesystem;

TEST(DatasetFolderName, ManifestNameWithSlashAndDotDotStaysInsideTheRoot) {
  test_support::TempDir dir;
  const fs::path root = dir.path() / "a" / "b" / "data";
  const std::string name = "../../escaped/x";
  SyntheticSpec spec;
  spec.scenario = name;
  spec.num_cavs = 1;
  spec.num_frames = 2;
  write_synthetic_dataset(root.string(), spec);

  // root/test/../../escaped/x would be a/b/escaped/x.
  EXPECT_FALSE(fs::exists(root.parent_path() / "escaped")) << "left the dataset root";
  // Every file is under root/test/<one component>/.
  const std::string folder = safe_file_component(name);
  EXPECT_EQ(folder.find('/'), std::string::npos) << folder;
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir.path())) {
    if (!e.is_regular_file()) continue;
    ++files;
    const fs::path rel = fs::relative(e.path(), root);
    EXPECT_NE(*rel.begin(), "..") << e.path();
    if (rel.filename() != "manifest.json") {
      ASSERT_GE(std::distance(rel.begin(), rel.end()), 3) << rel;
      EXPECT_EQ(*std::next(rel.begin()), folder) << rel;
    }
  }
  EXPECT_GT(files, 4u);  // protocol, manifest and two frames of files

  DatasetReader reader(root.string());
  EXPECT_EQ(reader.scenarios("test"), std::vector<std::string>{folder});
  EXPECT_EQ(reader.frames("test", folder, 0), (std::vector<int>{0, 1}));
  EXPECT_EQ(reader.frames("test", name, 0), (std::vector<int>{0, 1}));  // same folder
  EXPECT_EQ(reader.load_frame("test", name, 0, 1).frame, 1);

  // Resuming with the same manifest name is the same scenario, not a differing one.
  ScenarioProtocol p = reader.protocol("test", folder);
  EXPECT_EQ(p.scenario, name);  // the yaml keeps the name as given
  EXPECT_NO_THROW(
      check_same_generation(root.string(), p, read_manifest(root.string()).config_json, {}));
}
