#pragma once
// The gen-data / lidar CLI tests' vocabulary: tests/support's helpers under the names
// these tests use, and the default scenario.
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "coopsim/test_support/files.hpp"
#include "coopsim/test_support/paths.hpp"
#include "coopsim/test_support/process.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::cli::test {

using test_support::CliResult;
using test_support::coopsim_binary;
using test_support::read_bytes;
using test_support::run_coopsim;
using test_support::tree_bytes;

inline std::string urban_grid() {
  return test_support::scenario_manifest("urban_grid");
}

// A fresh, empty folder under the build tree (one per process: see temp_dir.hpp).
inline std::string fresh_dir(const std::string& name) {
  return test_support::fresh_dir("apps", name);
}

}  // namespace coopsim::cli::test
