// check_output_file: a result file that cannot be written is refused before the work.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "coopsim/common/error.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/test_support/temp_dir.hpp"

using namespace coopsim;
namespace fs = std::filesystem;

TEST(CheckOutputFile, AFolderIsAUsageErrorNamingTheOption) {
  test_support::TempDir dir;
  try {
    check_output_file(dir.str(), "train --out");
    FAIL() << "an existing folder was accepted as the file to write";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("train --out: '" + dir.str() + "' is a folder"),
              std::string::npos)
        << e.what();
  }
}

TEST(CheckOutputFile, AnUnwritablePlaceIsAnErrorNamingThePath) {
  // /proc refuses new files even to root.
  try {
    check_output_file("/proc/self/model.pt", "train --out");
    FAIL() << "a file under /proc was accepted";
  } catch (const UsageError&) {
    FAIL() << "not a usage error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/self/model.pt: cannot be written"),
              std::string::npos)
        << e.what();
  }
}

TEST(CheckOutputFile, AWritableFileIsAcceptedAndNothingIsLeftBehind) {
  test_support::TempDir dir;
  const std::string path = dir / "sub/model.pt";
  check_output_file(path, "train --out");
  EXPECT_TRUE(fs::is_directory(dir / "sub"));  // its folder is made
  EXPECT_TRUE(fs::is_empty(dir / "sub"));      // no probe, no file yet
  std::ofstream(path) << "old";
  EXPECT_NO_THROW(check_output_file(path, "train --out"));  // overwriting is fine
}
