#pragma once
// The one way a command makes the folder it writes its results into, and checks a
// result file it will write only at its end.
#include <string>

namespace coopsim {

// Creates `dir` and its parents (nothing if it exists); throws coopsim::Error naming
// the folder and the system's reason.
void create_output_dir(const std::string& dir);

// Before a long job whose result file `path` is written last (a training's checkpoint):
// `path` must not be a folder (UsageError naming `option`), its folder is created, and
// a file must be creatable there and `path` writable if it exists (Error naming the path
// and the system's reason). Hours of work then never end in "cannot write".
void check_output_file(const std::string& path, const std::string& option);

}  // namespace coopsim
