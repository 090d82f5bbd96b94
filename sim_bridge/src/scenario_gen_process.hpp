#pragma once
// Running SUMO's command-line tools from the generator: argv (no shell quoting),
// output captured to a log so a failure can say why.
#include <string>
#include <vector>

namespace coopsim::sim_bridge::detail {

// Runs argv[0] (searched in PATH) with its output in log_path; throws
// coopsim::Error(where, ...) naming the command, its exit status and the log tail when
// it cannot start or exits non-zero.
void run_tool(const std::vector<std::string>& argv, const std::string& log_path,
              const std::string& where = "scenario new");

// Removes the comment blocks SUMO tools put before the root element (they carry the
// generation date and absolute paths), so output is reproducible byte for byte.
void strip_header_comments(const std::string& xml_path);

}  // namespace coopsim::sim_bridge::detail
