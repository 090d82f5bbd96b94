#pragma once
// A DDS domain participant (RAII), the process's door to one coopsim DDS domain.
//
// Error model: creating DDS entities is fatal when it fails (coopsim::Error with the
// DDS return code text); received samples are never trusted (see validation.hpp).
//
// Networking: the default config works on one host for up to 64 agents: the loopback
// interface declared multicast="true" (Linux `lo` has no MULTICAST flag, and without the
// declaration Cyclone falls back to unicast discovery limited to 10 participants).
// Across hosts, name an interface (e.g. "eth0") and/or a peer list.
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/comm/dds_security.hpp"
#include "coopsim/common/yaml_config.hpp"

namespace coopsim::comm {

// The most participants one host can hold in a domain with unicast discovery: each takes
// a port pair from 7410 + 2 * index, and 7410 + 2 * 119 < 7650, the next domain's base.
inline constexpr uint32_t kMaxParticipantsPerHost = 120;

struct ParticipantConfig {
  uint32_t domain_id = 0;             // 0..232
  std::string interface_name = "lo";  // empty: Cyclone picks the default interface
  bool multicast = true;              // SPDP discovery over multicast on the interface
  std::vector<std::string> peers;     // unicast discovery peers (addresses or host names)
  // Per host when discovering via unicast peers (kMaxParticipantsPerHost). Every
  // participant of a process must agree: Cyclone has one configuration per domain.
  uint32_t max_participants = kMaxParticipantsPerHost;
  bool large_samples = true;  // 64 KB datagrams + 8 MB socket buffers (features)
  // Readers of this participant skip samples from its own writers. Leave false when
  // several agents share one participant (they must hear each other); set true for a
  // participant per agent: it saves delivering (copying, deserializing) every own
  // 100 KB feature sample locally (bench_comm_latency shows both modes).
  bool ignore_own_samples = false;
  // Participants only match others with the same tag (Cyclone Discovery/Tag): keeps
  // runs (or test suites) that share a machine and a domain id apart. Empty: no tag.
  std::string domain_tag;
  // DDS Security (dds_security.hpp): authentication, access control and encryption with
  // the identity's files; empty dir: plain DDS, exactly as without this field.
  DdsSecurityConfig security;
  // Writers in the partition named after their owner, readers in "*" (what per-CAV
  // access control needs). Always on with security; off by default so plain runs keep
  // the default partition (a plain test peer may turn it on to mimic a secured one).
  bool owner_partitions = false;
};

// Reads a `dds` block (keys as the fields above; `interface` for interface_name):
//   dds: {domain_id: 7, interface: eth0, multicast: false, peers: [10.0.0.2],
//         max_participants: 120, large_samples: true, ignore_own_samples: false,
//         domain_tag: run-42}
// Unknown keys and out-of-range values are errors naming the file and key.
ParticipantConfig load_participant_config(YamlReader& reader);

// The Cyclone XML configuration for `config` (exposed for tests and `--print-config`).
std::string cyclone_config_xml(const ParticipantConfig& config);

// Validates ranges; throws coopsim::Error naming `where` and the field.
void check_participant_config(const ParticipantConfig& config, const std::string& where);

// "" when `name` is empty (Cyclone's choice) or a network interface of this host, else
// why not: "no such network interface (have: lo, eth0)". Participant checks it before
// creating the domain (Cyclone itself only says "create_domain: Error"); the CLI checks
// its --dds-interface with it too.
std::string network_interface_problem(const std::string& name);

class Participant {
 public:
  explicit Participant(const ParticipantConfig& config = {});
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  int32_t handle() const { return participant_; }  // dds_entity_t
  uint32_t domain_id() const { return domain_id_; }
  bool ignore_own_samples() const { return ignore_own_samples_; }
  bool secured() const { return secured_; }
  bool owner_partitions() const { return owner_partitions_; }
  const std::string& identity() const { return identity_; }  // "" when plain

 private:
  int32_t participant_ = 0;
  uint32_t domain_id_ = 0;
  bool ignore_own_samples_ = false;
  bool secured_ = false, owner_partitions_ = false;
  std::string identity_;
};

}  // namespace coopsim::comm
