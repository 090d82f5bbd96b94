#include "cli_main.hpp"

#include <spdlog/spdlog.h>

#include <csignal>
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "coopsim/common/cpu_isa.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/interrupted.hpp"
#include "stop_signals.hpp"

namespace coopsim::cli {

namespace {

// "coopsim world render": the subcommands the parse selected, for a failure that
// names no file of its own (out of memory).
std::string command_line_name(const CLI::App& app) {
  std::string name = "coopsim";
  for (const CLI::App* a = &app;;) {
    const auto subs = a->get_subcommands();
    if (subs.empty()) return name;
    a = subs.front();
    name += " " + a->get_name();
  }
}

// A bare "std::bad_alloc" says neither what ran out nor where. By the time a handler
// runs the stack is unwound, so the few bytes of this message are free again.
int report_out_of_memory(const char* command, const char* sub, const std::bad_alloc& e) {
  std::fprintf(stderr,
               "coopsim: error: out of memory while running `%s%s%s` (%s): the input is larger "
               "than this machine's memory or the process limit (ulimit -v)\n",
               command, *sub ? " " : "", sub, e.what());
  return 1;
}

int parse_and_run(int argc, char** argv, void (*add_commands)(CLI::App& app)) {
  // COOPSIM_MAX_ISA caps every CPU-dispatched path (raycast, Embree, libtorch); it is
  // checked before anything runs and handed to libtorch (through the environment,
  // which coopsim-torch inherits) before its first kernel.
  try {
    coopsim::cpu_isa_in_use();
    coopsim::export_library_isa_caps();
  } catch (const coopsim::UsageError& e) {
    std::fprintf(stderr, "coopsim: usage: %s\n", e.what());
    return 2;
  }
  CLI::App app{"coopsim: closed-loop cooperative perception (CORE) on SUMO traffic", "coopsim"};
  app.require_subcommand(1);
  app.set_version_flag("--version", COOPSIM_VERSION);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
  app.parse_complete_callback([&] { spdlog::set_level(spdlog::level::from_str(log_level)); });
  add_commands(app);

  try {
    app.parse(argc, argv);  // subcommand callbacks run inside parse
  } catch (const coopsim::Interrupted& e) {
    // Every stop ends here alike: after the summary (stop_signals.hpp, no message), or
    // from a wait that ended before there was anything to summarise (connecting to
    // SUMO, waiting for agent processes), which says what it was waiting for.
    if (*e.what() != '\0') std::fprintf(stderr, "coopsim: %s\n", e.what());
    const int sig = e.signal_number() != 0 ? e.signal_number() : last_stop_signal();
    return 128 + (sig != 0 ? sig : SIGTERM);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const coopsim::UsageError& e) {
    std::fprintf(stderr, "coopsim: usage: %s\n", e.what());
    return 2;
  } catch (const coopsim::Error& e) {
    std::fprintf(stderr, "coopsim: error: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc& e) {
    return report_out_of_memory(command_line_name(app).c_str(), "", e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coopsim: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int run_cli(int argc, char** argv, void (*add_commands)(CLI::App& app)) {
  try {
    return parse_and_run(argc, argv, add_commands);
  } catch (const std::bad_alloc& e) {
    // Out of memory before the parse chose a command (building the options), or while
    // naming it: the first argument is the best name left.
    return report_out_of_memory("coopsim", argc > 1 ? argv[1] : "", e);
  }
}

}  // namespace coopsim::cli
