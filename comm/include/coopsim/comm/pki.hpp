#pragma once
// `coopsim pki init`: a run's CA, identity certificates and signed governance and
// permissions documents (layout and identities in dds_security.hpp), made with the
// system's `openssl` binary run as a child process (Debian's; nothing is downloaded).
//
// What each identity may do (the permissions documents; default DENY):
//   <cav id>  publish coopsim_features, _perception, _control, _ready, _points, _boxes
//             in partition <cav id> only; subscribe to every topic in every partition
//   bridge    publish coopsim_world in partition bridge; subscribe everywhere
//   server    subscribe everywhere, publish nothing
//   run       the embedded run (bridge, scorer and all CAVs in one process): the
//             bridge's and every listed CAV's publications; subscribe everywhere
// The governance document (domains 0..230, all Cyclone 0.10 accepts there) admits authenticated
// participants only, checks join, read and write access, encrypts discovery and
// liveliness, and encrypts every user-topic submessage (payload inside it).
//
// Error model: missing openssl, an unusable or non-empty folder, a bad identity name
// and a failing openssl step are coopsim::Error naming the folder, the name or the
// command and its last output line. The folder is written under a temporary name and
// renamed at the end, so a failed init leaves nothing half made; an existing PKI
// folder is never overwritten.
#include <string>
#include <vector>

namespace coopsim::comm {

struct PkiConfig {
  std::string dir;                  // created; must not exist or be empty
  std::vector<std::string> cavs;    // CAV identities (the scenario's CAV ids), at least one
  int validity_days = 3650;         // of the CA and every certificate, 1..36500
  std::string openssl = "openssl";  // the binary: a name looked up on PATH, or a path
};

// The topics a CAV may publish (its own partition only), from topics.hpp's names.
std::vector<std::string> cav_publish_topics();

// Throws coopsim::Error (see above); returns the identities made, in order.
std::vector<std::string> pki_init(const PkiConfig& config);

// The XML texts pki_init signs (exposed for tests and for reading what is granted).
std::string governance_xml();
std::string permissions_xml(const std::string& identity, const std::vector<std::string>& topics,
                            const std::vector<std::string>& partitions, int validity_days);

}  // namespace coopsim::comm
