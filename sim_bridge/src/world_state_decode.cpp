#include "world_state_decode.hpp"

#include "coopsim/sim_bridge/traci_constants.hpp"
#include "coopsim/sim_bridge/traci_error.hpp"

namespace coopsim::sim_bridge {

using namespace traci;

const std::vector<std::uint8_t>& dynamic_vehicle_vars() {
  static const std::vector<std::uint8_t> vars = {kVarPosition3D, kVarAngle, kVarSpeed, kVarLaneId,
                                                 kVarSlope};
  return vars;
}

const std::vector<std::uint8_t>& static_vehicle_vars() {
  static const std::vector<std::uint8_t> vars = {kVarType, kVarLength, kVarWidth, kVarHeight};
  return vars;
}

const std::vector<std::uint8_t>& all_vehicle_vars() {
  static const std::vector<std::uint8_t> vars = [] {
    std::vector<std::uint8_t> v = dynamic_vehicle_vars();
    v.insert(v.end(), static_vehicle_vars().begin(), static_vehicle_vars().end());
    return v;
  }();
  return vars;
}

namespace {

void decode_vehicle(const SubscriptionResult& obj, const SubscriptionResults& res,
                    std::vector<SumoVehicleRecord>& out, const StaticCache& statics) {
  SumoVehicleRecord v;
  v.id = std::string(obj.object_id);
  bool has_type = false;
  for (std::size_t i = obj.first_var; i < obj.first_var + obj.var_count; ++i) {
    const VarValue& var = res.vars[i];
    switch (var.var_id) {
      case kVarPosition3D: {
        const Vec3 front = var.as_position3d();
        v.x_m = front.x;
        v.y_m = front.y;
        v.z_m = front.z;
        break;
      }
      case kVarAngle:
        v.angle_deg = var.as_double();
        break;
      case kVarSlope:
        v.slope_deg = var.as_double();
        break;
      case kVarSpeed:
        v.speed_mps = var.as_double();
        break;
      case kVarType:
        v.type_id = std::string(var.as_string());
        has_type = true;
        break;
      case kVarLength:
        v.length_m = var.as_double();
        break;
      case kVarWidth:
        v.width_m = var.as_double();
        break;
      case kVarHeight:
        v.height_m = var.as_double();
        break;
      case kVarLaneId:
        v.lane_id = std::string(var.as_string());
        break;
      default:
        break;  // a variable someone else subscribed: not part of the world
    }
  }
  if (!has_type) {
    const auto it = statics.find(v.id);
    if (it == statics.end()) {
      throw TraciError("vehicle.subscribe", "no type/size known for vehicle '" + v.id + "'");
    }
    v.type_id = it->second.type_id;
    v.length_m = it->second.length_m;
    v.width_m = it->second.width_m;
    v.height_m = it->second.height_m;
  }
  out.push_back(std::move(v));
}

void copy_ids(const VarValue& var, std::vector<std::string>& out) {
  out.clear();
  var.for_each_string([&](std::string_view s) { out.emplace_back(s); });
}

}  // namespace

void decode_step(const SubscriptionResults& res, SumoStepRecord& world,
                 const StaticCache& statics) {
  world.departed.clear();
  world.arrived.clear();
  world.colliding.clear();
  world.vehicles.clear();
  for (const auto& obj : res.objects) {
    if (obj.response_id == kResponseSubscribeVehicleVariable) {
      decode_vehicle(obj, res, world.vehicles, statics);
      continue;
    }
    if (obj.response_id != kResponseSubscribeSimVariable) continue;
    for (std::size_t i = obj.first_var; i < obj.first_var + obj.var_count; ++i) {
      const VarValue& var = res.vars[i];
      switch (var.var_id) {
        case kVarTime:
          world.sim_time_s = var.as_double();
          break;
        case kVarDepartedVehicleIds:
          copy_ids(var, world.departed);
          break;
        case kVarArrivedVehicleIds:
          copy_ids(var, world.arrived);
          break;
        case kVarCollidingVehicleIds:
          copy_ids(var, world.colliding);
          break;
        default:
          break;
      }
    }
  }
}

void decode_vehicles(const SubscriptionResults& res, std::vector<SumoVehicleRecord>& out,
                     StaticCache& statics) {
  for (const auto& obj : res.objects) {
    if (obj.response_id == kResponseGetVehicleVariable) {
      StaticAttributes& s = statics[std::string(obj.object_id)];
      const VarValue& var = res.vars[obj.first_var];
      switch (var.var_id) {
        case kVarType:
          s.type_id = std::string(var.as_string());
          break;
        case kVarLength:
          s.length_m = var.as_double();
          break;
        case kVarWidth:
          s.width_m = var.as_double();
          break;
        case kVarHeight:
          s.height_m = var.as_double();
          break;
        default:
          break;
      }
    } else if (obj.response_id == kResponseSubscribeVehicleVariable) {
      decode_vehicle(obj, res, out, statics);
    }
  }
}

void decode_collisions(const VarValue& value, std::vector<SumoCollisionRecord>& out) {
  if (value.type != kTypeCompound) value.value.fail("collision list is not a compound");
  TraciReader r = value.value;
  r.i32();  // component count: not reliable, the list below carries its own size
  const auto typed_string = [&r]() {
    VarValue v = read_typed_value(r, kVarCollisions);
    return std::string(v.as_string());
  };
  const auto typed_double = [&r]() { return read_typed_value(r, kVarCollisions).as_double(); };
  if (r.u8() != kTypeInteger) r.fail("collision list: expected the count as an integer");
  const std::int32_t n = r.i32();
  if (n < 0) r.fail("collision list: negative count");
  for (std::int32_t i = 0; i < n; ++i) {
    SumoCollisionRecord c;
    c.collider = typed_string();
    c.victim = typed_string();
    typed_string();  // collider type
    typed_string();  // victim type
    c.collider_speed_mps = typed_double();
    c.victim_speed_mps = typed_double();
    c.type = typed_string();
    c.lane_id = typed_string();
    typed_double();  // position on the lane
    out.push_back(std::move(c));
  }
}

}  // namespace coopsim::sim_bridge
