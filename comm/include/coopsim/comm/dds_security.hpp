#pragma once
// DDS Security (OMG DDS-Security 1.1 through Cyclone's built-in plugins): which identity
// of a `coopsim pki init` folder a participant uses, and where its files are.
//
// Layout of a security folder (made by pki.hpp's pki_init):
//   DIR/ca.pem                      the run's CA: identity CA and permissions CA at once
//   DIR/governance.xml, .p7s        domain rules (authentication, access control and
//                                   encryption of discovery, liveliness and data), signed
//   DIR/<identity>/cert.pem, key.pem   the identity's certificate (CN=<identity>) and key
//   DIR/<identity>/permissions.xml, .p7s  what it may publish and subscribe, signed
// Identities: each CAV (its id), `bridge` (world), `server` (reads only) and `run` (the
// embedded run: bridge, scorer and every CAV in one process).
//
// Per-CAV rights use partitions: the topics are shared and keyed by sender, so on a
// secured participant every writer is in the partition named after its owner (a CAV's
// id, or `bridge`) and every reader subscribes to "*"; the permissions of cav_0 allow
// publishing only in partition cav_0 (Cyclone's access control checks the partition
// QoS of local and remote writers). Plain participants keep the default partition.
//
// Error model: a missing folder or file is a coopsim::Error naming it, before Cyclone
// sees anything; a participant that Cyclone's plugins refuse (another CA's certificate,
// a key that does not match, a bad signature) is an Error naming the files and Cyclone's
// reason. A remote participant or endpoint rejected by security is not an error: Cyclone
// ignores it, and security_rejections() counts its warnings (logged once each).
#include <cstdint>
#include <string>

namespace coopsim::comm {

struct DdsSecurityConfig {
  std::string dir;       // a `coopsim pki init` folder; empty: no security (plain DDS)
  std::string identity;  // a sub-folder of `dir`: cav id, bridge, server or run
  bool enabled() const { return !dir.empty(); }
};

// The files of one identity; every path checked to exist.
struct SecurityFiles {
  std::string ca;  // identity CA and permissions CA
  std::string governance;
  std::string certificate, private_key, permissions;
};

// Throws coopsim::Error naming the folder, identity or file that is missing, and
// `where` (e.g. "--dds-security").
SecurityFiles security_files(const DdsSecurityConfig& config, const std::string& where);

// "" when `name` can be an identity / partition name (1..64 of [A-Za-z0-9_.-], not
// starting with '.'): it becomes a folder, an XML text and a partition, where '*', '?',
// '[' would be patterns. Otherwise why not.
std::string security_name_problem(const std::string& name);

// Remote peers or endpoints Cyclone's security refused with a warning since the process
// started (not allowed by permissions, security attributes mismatch, a failed handshake
// step), each kind logged once (spdlog warn). Cyclone 0.10 refuses a plain peer and a
// peer of another CA silently (only its discovery trace says so): those are ignored
// without a count, and never stop the run.
uint64_t security_rejections();

// Absolute paths of Cyclone's plugins (Debian: not on the loader path), overridable by
// COOPSIM_DDS_SECURITY_LIBDIR for other installs.
std::string security_plugin_dir();

}  // namespace coopsim::comm
