#include "coopsim/test_support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include "coopsim/test_support/paths.hpp"

namespace coopsim::test_support {

std::string fresh_dir(const std::string& suite, const std::string& name) {
  const auto dir = std::filesystem::path(binary_dir()) / "test_out" / suite /
                   (name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

TempDir::TempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string suite = info ? info->test_suite_name() : "none";
  const std::string name = info ? info->name() : "none";
  std::string stem = "coopsim_" + suite + "_" + name + "_" + std::to_string(::getpid());
  for (char& c : stem)  // parameterised tests have '/' in their names
    if (c == '/') c = '_';
  path_ = std::filesystem::temp_directory_path() / stem;
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace coopsim::test_support
