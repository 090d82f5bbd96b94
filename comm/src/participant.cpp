#include "coopsim/comm/participant.hpp"

#include <ifaddrs.h>
#include <net/if.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <sstream>

#include "dds_check.hpp"
#include "qos.hpp"
#include "security_log.hpp"

namespace coopsim::comm {

namespace {

// DDS domains are process-wide in Cyclone: dds_create_domain() fails for an id that
// already exists, and deleting a domain deletes every participant in it. Several
// Participants of one process (tests, `coopsim run`) share the domain through this
// reference count, the only global state in comm, mirroring Cyclone's own.
struct DomainEntry {
  dds_entity_t domain = 0;
  std::string xml;
  int users = 0;
};
std::mutex g_domains_mutex;
std::map<uint32_t, DomainEntry> g_domains;

void acquire_domain(uint32_t id, const std::string& xml) {
  std::lock_guard<std::mutex> lock(g_domains_mutex);
  auto it = g_domains.find(id);
  if (it != g_domains.end()) {
    if (it->second.xml != xml) {
      throw Error("comm participant domain " + std::to_string(id),
                  "already configured differently in this process");
    }
    ++it->second.users;
    return;
  }
  const dds_entity_t d = detail::dds_entity(dds_create_domain(id, xml.c_str()), "create_domain",
                                            "domain " + std::to_string(id));
  g_domains[id] = DomainEntry{d, xml, 1};
}

void release_domain(uint32_t id) {
  std::lock_guard<std::mutex> lock(g_domains_mutex);
  auto it = g_domains.find(id);
  if (it == g_domains.end()) return;
  if (--it->second.users == 0) {
    dds_delete(it->second.domain);  // teardown: nothing sensible to do on failure
    g_domains.erase(it);
  }
}

}  // namespace

void check_participant_config(const ParticipantConfig& c, const std::string& where) {
  if (c.domain_id > 232) throw Error(where + ": domain_id", "must be in [0, 232]");
  if (c.max_participants < 1 || c.max_participants > kMaxParticipantsPerHost) {
    throw Error(where + ": max_participants",
                "must be in [1, " + std::to_string(kMaxParticipantsPerHost) + "]");
  }
  for (const auto& p : c.peers) {
    if (p.empty() || p.find_first_of("<>\"&'") != std::string::npos) {
      throw Error(where + ": peers", "invalid peer address '" + p + "'");
    }
  }
  if (c.domain_tag.find_first_of("<>\"&'") != std::string::npos) {
    throw Error(where + ": domain_tag", "invalid tag '" + c.domain_tag + "'");
  }
  if (c.interface_name.find_first_of("<>\"&'") != std::string::npos) {
    throw Error(where + ": interface", "invalid interface name '" + c.interface_name + "'");
  }
}

std::string network_interface_problem(const std::string& name) {
  if (name.empty() || ::if_nametoindex(name.c_str()) != 0) return "";
  std::vector<std::string> have;
  ifaddrs* list = nullptr;
  if (::getifaddrs(&list) == 0) {
    for (const ifaddrs* a = list; a; a = a->ifa_next)
      if (a->ifa_name && std::find(have.begin(), have.end(), a->ifa_name) == have.end())
        have.emplace_back(a->ifa_name);
    ::freeifaddrs(list);
  }
  std::string names;
  for (const std::string& h : have) names += (names.empty() ? "" : ", ") + h;
  return "no such network interface (have: " + (names.empty() ? "none found" : names) + ")";
}

std::string cyclone_config_xml(const ParticipantConfig& c) {
  std::ostringstream x;
  x << "<CycloneDDS><Domain id=\"any\"><General>";
  if (!c.interface_name.empty()) {
    x << "<Interfaces><NetworkInterface name=\"" << c.interface_name << "\"";
    if (c.multicast) x << " multicast=\"true\"";
    x << "/></Interfaces>";
  }
  x << "<AllowMulticast>" << (c.multicast ? "true" : "false") << "</AllowMulticast>";
  if (c.large_samples) {
    // Fewer, larger datagrams: the notes measured ~95 us vs ~220 us one-way at 300 KB.
    x << "<MaxMessageSize>65500B</MaxMessageSize><FragmentSize>65000B</FragmentSize>";
  }
  x << "</General><Discovery>";
  if (!c.domain_tag.empty()) x << "<Tag>" << c.domain_tag << "</Tag>";
  // Unicast discovery probes one port pair per participant index, so the index range
  // bounds how many participants a host may run.
  x << "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>"
    << (c.max_participants - 1) << "</MaxAutoParticipantIndex>";
  if (!c.peers.empty()) {
    x << "<Peers>";
    for (const auto& p : c.peers) x << "<Peer address=\"" << p << "\"/>";
    x << "</Peers>";
  }
  x << "</Discovery>";
  if (c.large_samples) {
    x << "<Internal><SocketReceiveBufferSize min=\"default\" max=\"8MB\"/>"
         "<SocketSendBufferSize min=\"default\" max=\"8MB\"/></Internal>";
  }
  x << "</Domain></CycloneDDS>";
  return x.str();
}

namespace {

constexpr uint32_t kMaxSecuredDomainId = 230;

// The DDS-Security participant properties (the spec's names, read by Cyclone's plugins).
// They go into the participant QoS rather than the domain XML so that participants of
// one process may hold different identities (the domain loads the plugins once).
detail::QosPtr security_qos(const SecurityFiles& f) {
  detail::QosPtr q(dds_create_qos());
  const std::string libs = security_plugin_dir();
  const auto file = [](const std::string& p) { return "file:" + p; };
  const std::pair<const char*, std::string> props[] = {
      {"dds.sec.auth.library.path", libs + "/libdds_security_auth.so"},
      {"dds.sec.auth.library.init", "init_authentication"},
      {"dds.sec.auth.library.finalize", "finalize_authentication"},
      {"dds.sec.crypto.library.path", libs + "/libdds_security_crypto.so"},
      {"dds.sec.crypto.library.init", "init_crypto"},
      {"dds.sec.crypto.library.finalize", "finalize_crypto"},
      {"dds.sec.access.library.path", libs + "/libdds_security_ac.so"},
      {"dds.sec.access.library.init", "init_access_control"},
      {"dds.sec.access.library.finalize", "finalize_access_control"},
      {"dds.sec.auth.identity_ca", file(f.ca)},
      {"dds.sec.auth.identity_certificate", file(f.certificate)},
      {"dds.sec.auth.private_key", file(f.private_key)},
      {"dds.sec.access.permissions_ca", file(f.ca)},
      {"dds.sec.access.governance", file(f.governance)},
      {"dds.sec.access.permissions", file(f.permissions)},
  };
  for (const auto& [name, value] : props) dds_qset_prop(q.get(), name, value.c_str());
  return q;
}

}  // namespace

Participant::Participant(const ParticipantConfig& config)
    : domain_id_(config.domain_id),
      ignore_own_samples_(config.ignore_own_samples),
      secured_(config.security.enabled()),
      owner_partitions_(config.owner_partitions || config.security.enabled()),
      identity_(config.security.enabled() ? config.security.identity : "") {
  check_participant_config(config, "comm participant");
  if (const std::string why = network_interface_problem(config.interface_name); !why.empty())
    throw Error("comm participant: interface " + config.interface_name, why);
  detail::QosPtr qos;
  SecurityFiles files;
  if (secured_) {
    if (config.domain_id > kMaxSecuredDomainId)
      throw Error("dds security: domain " + std::to_string(config.domain_id),
                  "secured domains are 0..230 (Cyclone 0.10's governance parser stops there)");
    files = security_files(config.security, "dds security");
    qos = security_qos(files);
    detail::install_security_log_sink();
    detail::capture_security_errors(true);  // only this creation's errors explain a failure
  }
  acquire_domain(config.domain_id, cyclone_config_xml(config));
  const dds_entity_t p = dds_create_participant(config.domain_id, qos.get(), nullptr);
  const std::string security_errors = secured_ ? detail::take_security_errors() : "";
  if (p < 0) {
    release_domain(config.domain_id);
    if (secured_) {
      // Cyclone's own reason (e.g. "Certificate verification error: unable to get local
      // issuer certificate") is only in its log: name the files and hand it on.
      std::string why = security_errors;
      if (why.empty()) why = dds_strretcode(p);
      throw Error("dds security: identity " + config.security.identity + " (" + files.certificate +
                      ", CA " + files.ca + ")",
                  "refused by Cyclone's security plugins: " + why);
    }
    detail::dds_check(p, "create_participant", "domain " + std::to_string(config.domain_id));
  }
  participant_ = p;
}

Participant::~Participant() {
  dds_delete(participant_);
  release_domain(domain_id_);
}

}  // namespace coopsim::comm
