#pragma once
// Private: turns TraCI subscription results into WorldState fields.
#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

#include "coopsim/sim_bridge/traci_reply.hpp"
#include "coopsim/sim_bridge/world_state.hpp"

namespace coopsim::sim_bridge {

// The variables every vehicle is subscribed to at its departure.
const std::vector<std::uint8_t>& vehicle_vars();

// A simulationStep's results: the simulation subscription fills time, departed,
// arrived and colliding; every vehicle subscription appends a VehicleState.
void decode_step(const traci::SubscriptionResults& res, WorldState& world,
                 const std::unordered_set<std::string>& cavs);
// Vehicle subscription results only (the answer to subscribe_vehicles).
void decode_vehicles(const traci::SubscriptionResults& res, WorldState& world,
                     const std::unordered_set<std::string>& cavs);
// SUMO's collision list (simulation variable 0x23): compound of
// [int n] then n x (collider, victim, collider type, victim type, collider speed,
// victim speed, collision type, lane, position), each a typed value.
void decode_collisions(const traci::VarValue& value, std::vector<Collision>& out);

}  // namespace coopsim::sim_bridge
