#pragma once
// Parsed TraCI replies, zero-copy: values are views into the message buffer, valid
// until the client's next command. The parser checks every length field against
// what follows (a command must consume exactly its declared length) and throws a
// TraciError naming the command on truncation, a wrong length, an unexpected id or
// an error status from SUMO.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "coopsim/common/geometry.hpp"
#include "coopsim/sim_bridge/traci_constants.hpp"
#include "coopsim/sim_bridge/traci_storage.hpp"

namespace coopsim::sim_bridge::traci {

// One variable of a subscription result or a get reply: the raw typed value.
struct VarValue {
  std::uint8_t var_id = 0;
  std::uint8_t type = 0;
  TraciReader value;  // exactly the bytes of the value (after the type byte)

  // Typed accessors: throw TraciError when the type does not match.
  double as_double() const;
  std::int32_t as_int() const;
  std::string_view as_string() const;
  Vec3 as_position3d() const;
  // Calls fn(std::string_view) for every element, no allocation.
  template <class Fn>
  void for_each_string(Fn&& fn) const {
    TraciReader r = checked(kTypeStringList);
    const std::int32_t n = r.i32();
    if (n < 0) r.fail("negative string list size");
    for (std::int32_t i = 0; i < n; ++i) fn(r.string());
  }
  std::vector<std::string> as_string_list() const;

 private:
  TraciReader checked(std::uint8_t expected_type) const;
};

// One subscription response: an object and its variables (a slice of `vars`).
struct SubscriptionResult {
  std::uint8_t response_id = 0;
  std::string_view object_id;
  std::size_t first_var = 0, var_count = 0;
};

// Subscription responses, flat so that a step reuses the same storage.
struct SubscriptionResults {
  std::vector<SubscriptionResult> objects;
  std::vector<VarValue> vars;
  void clear() {
    objects.clear();
    vars.clear();
  }
};

// Reads the status command of `command_id`; throws TraciError(command name, SUMO's
// message) on a non-OK status.
void read_status(TraciReader& r, std::uint8_t command_id);

// Reads one typed value's extent (type byte + value) and returns it as a VarValue.
VarValue read_typed_value(TraciReader& r, std::uint8_t var_id);

// Reads one variable-subscription response command and appends it to `out`.
void read_subscription_response(TraciReader& r, SubscriptionResults& out);

// A whole simulationStep reply: status, count, that many subscription responses.
// `message` is the message body after the 4-byte total length.
void parse_step_reply(const std::uint8_t* message, std::size_t size, SubscriptionResults& out);

// A get-variable reply: status of `command_id`, then `[response_id][var][id][typed]`.
// `object_id`, when given, receives the id the reply names.
VarValue parse_get_reply(TraciReader& r, std::uint8_t command_id, std::uint8_t response_id,
                         std::uint8_t var_id, std::string_view* object_id = nullptr);

// getVersion reply: API version and SUMO's identifier string.
struct VersionInfo {
  int api_version = 0;
  std::string identifier;
};
VersionInfo parse_version_reply(TraciReader& r);

}  // namespace coopsim::sim_bridge::traci
