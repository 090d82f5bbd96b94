// The `dds` config block (participant.hpp).
#include <string>

#include "coopsim/comm/participant.hpp"

namespace coopsim::comm {

ParticipantConfig load_participant_config(YamlReader& r) {
  ParticipantConfig c;
  r.get("domain_id", c.domain_id, 0u, 232u);
  r.get("interface", c.interface_name);
  r.get("multicast", c.multicast);
  if (r.has("peers")) {
    r.mark_seen("peers");
    const YAML::Node peers = r.node()["peers"];
    if (!peers.IsSequence()) r.fail("peers", "expected a list of addresses");
    for (const auto& p : peers) {
      if (!p.IsScalar()) r.fail("peers", "expected a list of addresses");
      c.peers.push_back(p.Scalar());
    }
  }
  r.get("max_participants", c.max_participants, 1u, kMaxParticipantsPerHost);
  r.get("large_samples", c.large_samples);
  r.get("ignore_own_samples", c.ignore_own_samples);
  r.get("domain_tag", c.domain_tag);
  r.finish();
  // Names the block ("file: dds") for the checks of peers and interface characters.
  std::string block = r.key_path("#");
  block.pop_back();
  if (!block.empty() && block.back() == '.') block.pop_back();
  check_participant_config(c, block.empty() ? r.file() : r.file() + ": " + block);
  return c;
}

}  // namespace coopsim::comm
