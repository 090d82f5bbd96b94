#include "coopsim/common/output_dir.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "coopsim/common/error.hpp"

namespace coopsim {

namespace fs = std::filesystem;

void create_output_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir, "cannot create the output folder: " + ec.message());
}

void check_output_file(const std::string& path, const std::string& option) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw UsageError(option, "'" + path + "' is a folder; give the file to write, e.g. " +
                                 (fs::path(path) / "model.pt").string());
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) create_output_dir(parent.string());
  if (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0)
    throw Error(path, std::string("cannot be written: ") + std::strerror(errno));
  // A probe beside it: the folder may exist but refuse new files (permissions, a
  // read-only file system).
  const std::string probe = path + ".probe-" + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) throw Error(path, std::string("cannot be written: ") + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace coopsim
