// `coopsim version`: the product version and the versions of the libraries it was
// built against, so a run's record can say exactly what produced it.
#include <spdlog/version.h>
#include <yaml-cpp/yaml.h>

#include <iostream>

#include "commands.hpp"
#include "coopsim/common/cpu_isa.hpp"

namespace coopsim::cli {

void add_version_command(CLI::App& app) {
  auto* sub = app.add_subcommand("version", "Print the coopsim version and library versions");
  sub->callback([] {
    std::cout << "coopsim " << COOPSIM_VERSION << "\n"
              << "spdlog " << SPDLOG_VER_MAJOR << "." << SPDLOG_VER_MINOR << "." << SPDLOG_VER_PATCH
              << "\n"
              << coopsim::cpu_isa_report() << "\n";
  });
}

}  // namespace coopsim::cli
