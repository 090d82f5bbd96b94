// `coopsim pki init DIR --cavs a,b,...`: the CA, certificates and signed governance and
// permissions of a secured run (comm/pki.hpp), for `--dds-security DIR` of run, agent,
// bridge and server. Refuses a folder that already holds a PKI or anything else.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "coopsim/comm/pki.hpp"

namespace coopsim::cli {

void add_pki_command(CLI::App& app) {
  auto* pki = app.add_subcommand("pki", "DDS Security certificates and permissions (openssl)");
  pki->require_subcommand(1);
  auto cfg = std::make_shared<comm::PkiConfig>();
  auto* init = pki->add_subcommand(
      "init",
      "Make a CA, an identity per CAV plus bridge, server and run, and signed governance and "
      "permissions (a CAV may publish only its own messages, only the bridge the world)");
  init->add_option("dir", cfg->dir, "folder to create (must not exist or be empty)")->required();
  init->add_option("--cavs", cfg->cavs, "CAV ids, comma separated (the scenario's CAV ids)")
      ->delimiter(',')
      ->required();
  init->add_option("--validity-days", cfg->validity_days, "of the CA and every certificate")
      ->capture_default_str();
  init->add_option("--openssl", cfg->openssl, "the openssl binary (name on PATH or a path)")
      ->capture_default_str();
  init->callback([cfg] {
    const auto names = comm::pki_init(*cfg);
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    std::printf("coopsim pki init: %s: CA, governance and %zu identities (%s)\n", cfg->dir.c_str(),
                names.size(), list.c_str());
    std::printf("  keep %s/ca.key off the machines that run: it signs new identities\n",
                cfg->dir.c_str());
  });
}

}  // namespace coopsim::cli
