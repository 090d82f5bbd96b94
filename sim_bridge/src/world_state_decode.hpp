#pragma once
// Private: turns TraCI subscription results into the transport-neutral records of
// sumo_link.hpp (the socket transport's half of what libsumo reads directly).
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "coopsim/sim_bridge/traci_reply.hpp"
#include "sumo_link.hpp"

namespace coopsim::sim_bridge {

// What a vehicle keeps for its whole trip (its vType's): read once at departure.
struct StaticAttributes {
  std::string type_id;
  double length_m = 0.0, width_m = 0.0, height_m = 0.0;
};
struct StaticCache : std::unordered_map<std::string, StaticAttributes> {};

// Variables that change per step (pose, speed, lane) and the static ones.
const std::vector<std::uint8_t>& dynamic_vehicle_vars();
const std::vector<std::uint8_t>& static_vehicle_vars();
// Both: the subscription when static attributes are subscribed every step.
const std::vector<std::uint8_t>& all_vehicle_vars();

// A simulationStep's results: the simulation subscription fills time, departed,
// arrived and colliding; every vehicle subscription appends a record.
// Static attributes not in a vehicle's subscription come from `statics`.
void decode_step(const traci::SubscriptionResults& res, SumoStepRecord& out,
                 const StaticCache& statics);
// The answer to subscribe_vehicles: get replies fill `statics`, then the
// subscriptions' current values append records.
void decode_vehicles(const traci::SubscriptionResults& res, std::vector<SumoVehicleRecord>& out,
                     StaticCache& statics);
// SUMO's collision list (simulation variable 0x23): compound of
// [int n] then n x (collider, victim, collider type, victim type, collider speed,
// victim speed, collision type, lane, position), each a typed value.
void decode_collisions(const traci::VarValue& value, std::vector<SumoCollisionRecord>& out);

}  // namespace coopsim::sim_bridge
