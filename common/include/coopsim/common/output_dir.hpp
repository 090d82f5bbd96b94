#pragma once
// The one way a command makes the folder it writes its results into.
#include <string>

namespace coopsim {

// Creates `dir` and its parents (nothing if it exists); throws coopsim::Error naming
// the folder and the system's reason.
void create_output_dir(const std::string& dir);

}  // namespace coopsim
