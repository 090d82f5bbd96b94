#include "coopsim/sim_bridge/traci_reply.hpp"

#include <cstdio>

#include "coopsim/sim_bridge/traci_constants.hpp"
#include "coopsim/sim_bridge/traci_error.hpp"

namespace coopsim::sim_bridge::traci {

namespace {

std::string hex(std::uint8_t v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", v);
  return buf;
}

// Compounds nest; a hostile reply must not recurse us into a stack overflow.
constexpr int kMaxCompoundDepth = 8;

void skip_value(TraciReader& r, std::uint8_t type, int depth) {
  switch (type) {
    case kTypeUByte:
    case kTypeByte:
      r.skip(1);
      return;
    case kTypeInteger:
    case kTypeColor:
      r.skip(4);
      return;
    case kTypeDouble:
      r.skip(8);
      return;
    case kTypePosition2D:
    case kTypeLonLat:
      r.skip(16);
      return;
    case kTypePosition3D:
    case kTypeLonLatAlt:
      r.skip(24);
      return;
    case kTypeBoundingBox:
      r.skip(32);
      return;
    case kTypeString:
      r.string();
      return;
    case kTypeRoadMapPosition:
      r.string();
      r.skip(9);
      return;
    case kTypeStringList: {
      const std::int32_t n = r.i32();
      if (n < 0) r.fail("negative string list size");
      for (std::int32_t i = 0; i < n; ++i) r.string();
      return;
    }
    case kTypeDoubleList: {
      const std::int32_t n = r.i32();
      if (n < 0 || static_cast<std::size_t>(n) > r.remaining() / 8) r.fail("bad double list size");
      r.skip(static_cast<std::size_t>(n) * 8);
      return;
    }
    case kTypePolygon: {
      std::int64_t n = r.u8();
      if (n == 0) n = r.i32();
      if (n < 0 || static_cast<std::size_t>(n) > r.remaining() / 16) r.fail("bad polygon size");
      r.skip(static_cast<std::size_t>(n) * 16);
      return;
    }
    case kTypeCompound: {
      if (depth >= kMaxCompoundDepth) r.fail("compound nested too deeply");
      const std::int32_t n = r.i32();
      if (n < 0) r.fail("negative compound size");
      for (std::int32_t i = 0; i < n; ++i) skip_value(r, r.u8(), depth + 1);
      return;
    }
    default:
      r.fail("unknown value type " + hex(type));
  }
}

}  // namespace

TraciReader VarValue::checked(std::uint8_t expected_type) const {
  if (type != expected_type) {
    value.fail("variable " + hex(var_id) + " has type " + hex(type) + ", expected " +
               hex(expected_type));
  }
  return value;
}

double VarValue::as_double() const {
  return checked(kTypeDouble).f64();
}
std::int32_t VarValue::as_int() const {
  return checked(kTypeInteger).i32();
}
std::string_view VarValue::as_string() const {
  TraciReader r = checked(kTypeString);
  return r.string();
}
Vec3 VarValue::as_position3d() const {
  TraciReader r = checked(kTypePosition3D);
  Vec3 p;
  p.x = r.f64();
  p.y = r.f64();
  p.z = r.f64();
  return p;
}
std::vector<std::string> VarValue::as_string_list() const {
  std::vector<std::string> out;
  for_each_string([&](std::string_view s) { out.emplace_back(s); });
  return out;
}

VarValue read_typed_value(TraciReader& r, std::uint8_t var_id) {
  VarValue v;
  v.var_id = var_id;
  v.type = r.u8();
  const std::size_t start = r.position();
  skip_value(r, v.type, 0);
  v.value = r.passed(start);
  return v;
}

void read_status(TraciReader& r, std::uint8_t command_id) {
  const char* name = command_name(command_id);
  r.set_context(name);
  TraciReader c = r.take(r.command_length());
  const std::uint8_t id = c.u8();
  if (id != command_id) c.fail("status for command " + hex(id) + ", expected " + hex(command_id));
  const std::uint8_t result = c.u8();
  const std::string_view description = c.string();
  if (!c.at_end()) c.fail("status command longer than its content (wrong length)");
  if (result != kStatusOk) {
    const char* kind = result == kStatusNotImplemented ? "not implemented" : "error";
    throw TraciError(name, std::string("SUMO answered ") + kind + ": " + std::string(description));
  }
}

void read_subscription_response(TraciReader& r, SubscriptionResults& out) {
  TraciReader c = r.take(r.command_length());
  SubscriptionResult res;
  res.response_id = c.u8();
  if (res.response_id < kResponseSubscribeFirst || res.response_id > kResponseSubscribeLast) {
    c.fail("not a variable subscription response: " + hex(res.response_id));
  }
  res.object_id = c.string();
  res.var_count = c.u8();
  res.first_var = out.vars.size();
  for (std::size_t i = 0; i < res.var_count; ++i) {
    const std::uint8_t var = c.u8();
    const std::uint8_t status = c.u8();
    VarValue v = read_typed_value(c, var);
    if (status != kStatusOk) {
      const std::string msg = v.type == kTypeString ? std::string(v.as_string()) : "(no message)";
      throw TraciError(c.context(), "subscribed variable " + hex(var) + " of '" +
                                        std::string(res.object_id) + "' failed: " + msg);
    }
    out.vars.push_back(v);
  }
  if (!c.at_end()) c.fail("subscription response longer than its variables (wrong length)");
  out.objects.push_back(res);
}

void parse_step_reply(const std::uint8_t* message, std::size_t size, SubscriptionResults& out) {
  TraciReader r(message, size, command_name(kCmdSimStep));
  read_status(r, kCmdSimStep);
  const std::int32_t n = r.i32();
  if (n < 0) r.fail("negative subscription count");
  for (std::int32_t i = 0; i < n; ++i) read_subscription_response(r, out);
  if (!r.at_end()) r.fail("bytes after the last subscription response");
}

VarValue parse_get_reply(TraciReader& r, std::uint8_t command_id, std::uint8_t response_id,
                         std::uint8_t var_id, std::string_view* object_id) {
  read_status(r, command_id);
  TraciReader c = r.take(r.command_length());
  const std::uint8_t id = c.u8();
  if (id != response_id) c.fail("response " + hex(id) + ", expected " + hex(response_id));
  const std::uint8_t var = c.u8();
  if (var != var_id) c.fail("variable " + hex(var) + ", expected " + hex(var_id));
  const std::string_view id_in_reply = c.string();
  if (object_id != nullptr) *object_id = id_in_reply;
  VarValue v;
  v.var_id = var_id;
  v.type = c.u8();
  if (v.type == kTypeCompound) {
    // A compound's component count is not always the number of typed values that
    // follow (SUMO's collision list), so a get's compound is the rest of the command
    // and its owner parses it field by field.
    v.value = c.take(c.remaining());
    return v;
  }
  const std::size_t start = c.position();
  skip_value(c, v.type, 0);
  v.value = c.passed(start);
  if (!c.at_end()) c.fail("get response longer than its value (wrong length)");
  return v;
}

VersionInfo parse_version_reply(TraciReader& r) {
  read_status(r, kCmdGetVersion);
  TraciReader c = r.take(r.command_length());
  if (c.u8() != kCmdGetVersion) c.fail("not a version response");
  VersionInfo info;
  info.api_version = c.i32();
  info.identifier = std::string(c.string());
  if (!c.at_end()) c.fail("version response longer than its content (wrong length)");
  return info;
}

const char* command_name(std::uint8_t command_id) {
  switch (command_id) {
    case kCmdGetVersion:
      return "getVersion";
    case kCmdSimStep:
      return "simulationStep";
    case kCmdSetOrder:
      return "setOrder";
    case kCmdClose:
      return "close";
    case kCmdGetVehicleVariable:
      return "vehicle.get";
    case kCmdSetVehicleVariable:
      return "vehicle.set";
    case kCmdSubscribeVehicleVariable:
      return "vehicle.subscribe";
    case kCmdGetSimVariable:
      return "simulation.get";
    case kCmdSubscribeSimVariable:
      return "simulation.subscribe";
    default:
      return "command";
  }
}

}  // namespace coopsim::sim_bridge::traci
