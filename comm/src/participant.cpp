#include "coopsim/comm/participant.hpp"

#include <ifaddrs.h>
#include <net/if.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <sstream>

#include "dds_check.hpp"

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
  if (c.max_participants < 1 || c.max_participants > 120) {
    throw Error(where + ": max_participants", "must be in [1, 120]");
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

Participant::Participant(const ParticipantConfig& config)
    : domain_id_(config.domain_id), ignore_own_samples_(config.ignore_own_samples) {
  check_participant_config(config, "comm participant");
  if (const std::string why = network_interface_problem(config.interface_name); !why.empty())
    throw Error("comm participant: interface " + config.interface_name, why);
  acquire_domain(config.domain_id, cyclone_config_xml(config));
  const dds_entity_t p = dds_create_participant(config.domain_id, nullptr, nullptr);
  if (p < 0) {
    release_domain(config.domain_id);
    detail::dds_check(p, "create_participant", "domain " + std::to_string(config.domain_id));
  }
  participant_ = p;
}

Participant::~Participant() {
  dds_delete(participant_);
  release_domain(domain_id_);
}

}  // namespace coopsim::comm
