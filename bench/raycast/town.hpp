#pragma once
// A procedurally generated town for the lidar benchmark: a grid of streets with
// dashed lane markings, blocks of non-convex many-sided buildings (~300k triangles
// at the default size) and vehicles driving in the lanes. Deterministic for a seed.
#include <cstdint>
#include <vector>

#include "coopsim/raycast/scene_input.hpp"

namespace coopsim::raycast::bench {

struct TownSpec {
  int blocks = 10;              // blocks per side
  double block_m = 80.0;        // block edge
  double street_m = 14.0;       // street width
  int buildings_per_side = 4;   // per block, per side
  int footprint_vertices = 64;  // non-convex outline vertices per building
  std::uint64_t seed = 1;
};

StaticWorld make_town(const TownSpec& spec);

// `count` vehicles in the lanes of the town; `phase_m` moves them all along their
// lane (one step of traffic = a small phase change).
std::vector<VehicleInstance> town_vehicles(const TownSpec& spec, int count, double phase_m);

}  // namespace coopsim::raycast::bench
