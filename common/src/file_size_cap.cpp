#include "coopsim/common/file_size_cap.hpp"

#include <filesystem>
#include <system_error>

#include "coopsim/common/error.hpp"

namespace coopsim {

std::string size_text(std::uintmax_t bytes) {
  if (bytes >= kMiB && bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  return std::to_string(bytes) + " bytes";
}

void check_file_size(const std::string& path, std::uintmax_t max_bytes, const char* what) {
  std::error_code ec;
  // Not a FIFO or a device either: their size says nothing about what a read returns.
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "not a regular file");
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) throw Error(path, "cannot tell its size: " + ec.message());
  if (bytes > max_bytes)
    throw Error(path, std::string(what) + " of " + std::to_string(bytes) +
                          " bytes is over the limit of " + size_text(max_bytes) +
                          " (refused before reading it)");
}

bool path_exists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec) && !ec;
}

}  // namespace coopsim
