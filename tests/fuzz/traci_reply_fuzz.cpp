// libFuzzer target: the TraCI reply parser (sim_bridge's traci_reply / traci_storage)
// and the decoding of its results into world records (world_state_decode), reading
// replies the way TraciClient reads them after each command.
//
// Input: [kind][header byte for kinds 2 and 4][message], the message being a reply's
// bytes after its 4-byte total length, i.e. what TraciClient::exchange hands the
// parser (the length itself is range-checked before anything is read: traci_client.cpp).
//   kind 0  simulationStep reply -> decode_step
//   kind 1  getVersion reply
//   kind 2  vehicle.get + vehicle.subscribe replies of subscribe_vehicles -> decode_vehicles;
//           header: bits 0-2 = vehicles - 1, bit 7 = the static variables came as gets
//   kind 3  simulation.get of the collision list -> decode_collisions
//   kind 4  the status of the command whose id is the header byte (set*, close, setOrder)
//   kind 5  simulation.subscribe reply
// The seeds are real SUMO replies (corpus/README.md says how they were captured).
#include "coopsim/sim_bridge/traci_constants.hpp"
#include "coopsim/sim_bridge/traci_reply.hpp"
#include "fuzz_input.hpp"
#include "world_state_decode.hpp"

namespace {

using namespace coopsim::sim_bridge;
using namespace coopsim::sim_bridge::traci;

// Reads every value the way its type says, as the bridge's decoders may.
void touch(const SubscriptionResults& res) {
  for (const VarValue& v : res.vars) {
    coopsim::fuzz::expect_ok_or_error([&] {
      switch (v.type) {
        case kTypeDouble:
          (void)v.as_double();
          break;
        case kTypeInteger:
          (void)v.as_int();
          break;
        case kTypeString:
          (void)v.as_string();
          break;
        case kTypePosition3D:
          (void)v.as_position3d();
          break;
        case kTypeStringList:
          (void)v.as_string_list();
          break;
        default:
          break;
      }
    });
  }
}

void step_reply(const std::uint8_t* msg, std::size_t size) {
  SubscriptionResults res;
  parse_step_reply(msg, size, res);
  touch(res);
  // Every vehicle in the reply is a tracked one whose static attributes are known.
  StaticCache statics;
  for (const auto& obj : res.objects) statics[std::string(obj.object_id)].type_id = "car";
  SumoStepRecord world;
  decode_step(res, world, statics);
}

// TraciClient::subscribe_vehicles' reading, for `vehicles` ids.
void subscribe_vehicles_reply(const std::uint8_t* msg, std::size_t size, int vehicles,
                              bool static_gets) {
  TraciReader r(msg, size, "vehicle.subscribe");
  SubscriptionResults res;
  const std::vector<std::uint8_t> none;
  const auto& gets = static_gets ? static_vehicle_vars() : none;
  for (int i = 0; i < vehicles; ++i) {
    for (std::uint8_t var : gets) {
      SubscriptionResult obj;
      obj.response_id = kResponseGetVehicleVariable;
      obj.first_var = res.vars.size();
      obj.var_count = 1;
      res.vars.push_back(parse_get_reply(r, kCmdGetVehicleVariable, kResponseGetVehicleVariable,
                                         var, &obj.object_id));
      res.objects.push_back(obj);
    }
    read_status(r, kCmdSubscribeVehicleVariable);
    read_subscription_response(r, res);
  }
  if (!r.at_end()) r.fail("bytes after the last subscription response");
  touch(res);
  StaticCache statics;
  std::vector<SumoVehicleRecord> out;
  decode_vehicles(res, out, statics);
}

void collisions_reply(const std::uint8_t* msg, std::size_t size) {
  TraciReader r(msg, size, "simulation.get");
  const VarValue v =
      parse_get_reply(r, kCmdGetSimVariable, kResponseGetSimVariable, kVarCollisions);
  std::vector<SumoCollisionRecord> out;
  decode_collisions(v, out);
}

void simulation_subscribe_reply(const std::uint8_t* msg, std::size_t size) {
  TraciReader r(msg, size, "simulation.subscribe");
  SubscriptionResults res;
  read_status(r, kCmdSubscribeSimVariable);
  read_subscription_response(r, res);
  if (!r.at_end()) r.fail("bytes after the subscription response");
  touch(res);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2 || size > coopsim::fuzz::kMaxInputBytes) return -1;
  const std::uint8_t kind = data[0] % 6, header = data[1];
  const bool has_header = kind == 2 || kind == 4;
  const std::uint8_t* msg = data + (has_header ? 2 : 1);
  const std::size_t n = size - (has_header ? 2 : 1);
  coopsim::fuzz::expect_ok_or_error([&] {
    switch (kind) {
      case 0:
        step_reply(msg, n);
        break;
      case 1: {
        TraciReader r(msg, n, "getVersion");
        parse_version_reply(r);
        break;
      }
      case 2:
        subscribe_vehicles_reply(msg, n, (header & 0x7) + 1, (header & 0x80) != 0);
        break;
      case 3:
        collisions_reply(msg, n);
        break;
      case 4: {
        TraciReader r(msg, n, "status");
        read_status(r, header);
        break;
      }
      default:
        simulation_subscribe_reply(msg, n);
        break;
    }
  });
  return 0;
}
