#pragma once
// Where things are: the source tree, the build tree, the built `coopsim` binary and
// the committed scenarios.
#include <string>

namespace coopsim::test_support {

const std::string& source_dir();
const std::string& binary_dir();
const std::string& coopsim_binary();  // <build>/bin/coopsim
// scenarios/<name>/scenario.yaml of the source tree (default: the default scenario).
std::string scenario_manifest(const std::string& name = "urban_grid");

}  // namespace coopsim::test_support
