#pragma once
// The light `coopsim` and its twin `coopsim-torch`.
//
// Commands that need no model (bridge, world, scenario, server, report, version,
// --help) run in `coopsim`, which does not link libtorch: it starts in a few
// milliseconds and a running `coopsim server` maps no torch library. Commands built on
// jobs/ (run, agent, eval, train, gen-data, lidar, bridge --domain) are executed by
// `coopsim-torch`, installed next to it, with the same arguments (execv: same pid,
// same signals, same exit status).
#include <string>

namespace coopsim::cli {

// True when argv names a command that only coopsim-torch has.
bool needs_torch_binary(int argc, char** argv);
// Replaces this process with coopsim-torch (next to this binary, or
// $COOPSIM_TORCH_BINARY); returns only on failure, with the reason.
std::string exec_torch_binary(int argc, char** argv);

}  // namespace coopsim::cli
