#pragma once
// What every coopsim fuzz target shares: the input size cap, the one exception a
// reader may throw, and a scratch file for readers that take a path.
//
// The contract a target checks: for any bytes, the reader returns a value or throws
// coopsim::Error (a one-line message naming the file or key). Anything else is a
// finding: a crash, a sanitizer report, another exception type escaping (yaml-cpp's,
// std::bad_alloc, std::out_of_range: the user would see it without the file), an
// allocation over -malloc_limit_mb, or a run over -timeout.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "coopsim/common/error.hpp"

namespace coopsim::fuzz {

// Larger inputs are refused before parsing (-1: libFuzzer keeps them out of the
// corpus). Real manifests, replies and samples of the seed corpora are far smaller;
// a cap keeps every iteration short so that 20 s of CI explore many inputs.
inline constexpr std::size_t kMaxInputBytes = 1 << 20;

// Runs `parse`; a coopsim::Error is the expected answer to a bad input. With
// COOPSIM_FUZZ_VERBOSE=1 the error is printed (to see why a seed is refused).
template <class Fn>
void expect_ok_or_error(Fn&& parse) {
  static const bool verbose = std::getenv("COOPSIM_FUZZ_VERBOSE") != nullptr;
  try {
    parse();
  } catch (const coopsim::Error& e) {
    if (verbose) std::fprintf(stderr, "coopsim::Error: %s\n", e.what());
  }
}

// A file the reader under test opens by path, rewritten for every input; in /dev/shm
// when there is one (no disk writes per iteration), one per process (-jobs / -fork).
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::is_directory("/dev/shm")
                                          ? "/dev/shm"
                                          : std::filesystem::temp_directory_path();
    dir_ = dir / ("coopsim_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / name).string();
  }
  ~ScratchFile() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  const std::string& path() const { return path_; }
  const std::filesystem::path& dir() const { return dir_; }

  // Writes `size` bytes of `data` to `path` (this file or a sibling in its folder).
  static void write(const std::string& path, const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) std::abort();  // the harness, not the reader, failed
    if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
  }
  void write(const std::uint8_t* data, std::size_t size) const { write(path_, data, size); }

 private:
  std::filesystem::path dir_;
  std::string path_;
};

}  // namespace coopsim::fuzz
