#pragma once
// Temporary folders. One folder per process and test: ctest runs each test in its own
// process, in parallel with -j, and a shared folder would be wiped by one test while
// another reads it.
#include <filesystem>
#include <string>

namespace coopsim::test_support {

// A fresh, empty <build>/test_out/<suite>/<name>_<pid> (kept after the test, for
// looking at what failed).
std::string fresh_dir(const std::string& suite, const std::string& name);

// A fresh folder named after the running GoogleTest test, removed when it goes.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string str() const { return path_.string(); }
  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& rel) const { return (path_ / rel).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace coopsim::test_support
