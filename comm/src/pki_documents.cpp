// The governance and permissions documents of `coopsim pki init` (pki.hpp). Element
// names follow the OMG DDS-Security 1.1 schemas, as Cyclone 0.10's access-control
// plugin parses them.
#include <ctime>
#include <sstream>

#include "coopsim/comm/pki.hpp"
#include "coopsim/comm/topics.hpp"

namespace coopsim::comm {

namespace {

// Every domain id Cyclone 0.10's parser accepts in these documents (0..230: it rejects
// 231 and 232, which plain coopsim runs may use; Participant refuses them secured).
constexpr const char* kDomains =
    "<domains><id_range><min>0</min><max>230</max></id_range></domains>";

std::string utc(std::time_t t) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  char s[32];
  std::strftime(s, sizeof s, "%Y-%m-%dT%H:%M:%S", &tm);
  return s;
}

}  // namespace

std::vector<std::string> cav_publish_topics() {
  std::vector<std::string> t;
  for (const Topic k : {Topic::features, Topic::perception, Topic::control, Topic::ready,
                        Topic::points, Topic::boxes})
    t.emplace_back(topic_spec(k).name);
  return t;
}

std::string governance_xml() {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
       "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"omg_shared_ca_governance.xsd\">\n"
       "<domain_access_rules><domain_rule>"
    << kDomains
    // A participant without a certificate of this CA is not admitted at all (and so
    // neither reads nor writes); admitted ones are checked against their permissions.
    << "<allow_unauthenticated_participants>false</allow_unauthenticated_participants>"
       "<enable_join_access_control>true</enable_join_access_control>"
       "<discovery_protection_kind>ENCRYPT</discovery_protection_kind>"
       "<liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>"
       // Whole-message protection would encrypt the already protected submessages again.
       "<rtps_protection_kind>NONE</rtps_protection_kind>"
       "<topic_access_rules><topic_rule><topic_expression>*</topic_expression>"
       "<enable_discovery_protection>true</enable_discovery_protection>"
       "<enable_liveliness_protection>true</enable_liveliness_protection>"
       "<enable_read_access_control>true</enable_read_access_control>"
       "<enable_write_access_control>true</enable_write_access_control>"
       // The submessage (sequence numbers, heartbeats, acks and the serialized sample in
       // it) is encrypted and authenticated: one AES-GCM pass over each 100 KB feature
       // message. data_protection_kind ENCRYPT would encrypt the payload a second time.
       "<metadata_protection_kind>ENCRYPT</metadata_protection_kind>"
       "<data_protection_kind>NONE</data_protection_kind>"
       "</topic_rule></topic_access_rules>"
       "</domain_rule></domain_access_rules>\n</dds>\n";
  return x.str();
}

std::string permissions_xml(const std::string& identity, const std::vector<std::string>& topics,
                            const std::vector<std::string>& partitions, int validity_days) {
  const std::time_t now = std::time(nullptr);
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
       "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"omg_shared_ca_permissions.xsd\">\n"
       "<permissions><grant name=\""
    << identity << "\"><subject_name>CN=" << identity
    << ",O=coopsim</subject_name>"
    // A day of slack before now: hosts whose clocks differ a little still agree.
    << "<validity><not_before>" << utc(now - 86400) << "</not_before><not_after>"
    << utc(now + static_cast<std::time_t>(validity_days) * 86400) << "</not_after></validity>"
    << "<allow_rule>" << kDomains;
  if (!topics.empty()) {
    x << "<publish><topics>";
    for (const auto& t : topics) x << "<topic>" << t << "</topic>";
    x << "</topics><partitions>";
    for (const auto& p : partitions) x << "<partition>" << p << "</partition>";
    x << "</partitions></publish>";
  }
  x << "<subscribe><topics><topic>*</topic></topics>"
       "<partitions><partition>*</partition></partitions></subscribe>"
       "</allow_rule><default>DENY</default></grant></permissions>\n</dds>\n";
  return x.str();
}

}  // namespace coopsim::comm
