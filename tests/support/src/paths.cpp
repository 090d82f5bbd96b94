#include "coopsim/test_support/paths.hpp"

namespace coopsim::test_support {

const std::string& source_dir() {
  static const std::string dir = COOPSIM_SOURCE_DIR;
  return dir;
}

const std::string& binary_dir() {
  static const std::string dir = COOPSIM_BINARY_DIR;
  return dir;
}

const std::string& coopsim_binary() {
  static const std::string bin = binary_dir() + "/bin/coopsim";
  return bin;
}

std::string scenario_manifest(const std::string& name) {
  return source_dir() + "/scenarios/" + name + "/scenario.yaml";
}

}  // namespace coopsim::test_support
