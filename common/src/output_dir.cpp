#include "coopsim/common/output_dir.hpp"

#include <filesystem>
#include <system_error>

#include "coopsim/common/error.hpp"

namespace coopsim {

void create_output_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(dir, "cannot create the output folder: " + ec.message());
}

}  // namespace coopsim
