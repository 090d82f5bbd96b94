#pragma once
// The CLI's common frame for both binaries (`coopsim`, `coopsim-torch`): the global
// options, COOPSIM_MAX_ISA, the subcommands `add_commands` registers, and one exit
// code per outcome: 0 success, 1 runtime failure (one-line cause on stderr), 2 bad
// usage, 128 + signal for a command stopped by SIGINT/SIGTERM (130/143,
// stop_signals.hpp).
#include <CLI/CLI.hpp>

namespace coopsim::cli {

int run_cli(int argc, char** argv, void (*add_commands)(CLI::App& app));

}  // namespace coopsim::cli
