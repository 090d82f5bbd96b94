#include "cli_main.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>

#include "coopsim/common/cpu_isa.hpp"
#include "coopsim/common/error.hpp"

namespace coopsim::cli {

int run_cli(int argc, char** argv, void (*add_commands)(CLI::App& app)) {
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
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const coopsim::UsageError& e) {
    std::fprintf(stderr, "coopsim: usage: %s\n", e.what());
    return 2;
  } catch (const coopsim::Error& e) {
    std::fprintf(stderr, "coopsim: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coopsim: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace coopsim::cli
