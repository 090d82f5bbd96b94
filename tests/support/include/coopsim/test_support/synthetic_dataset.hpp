#pragma once
// A small synthetic dataset in the OPV2V layout, built without SUMO or Embree: for
// tests of the reader and the scorer, and for trying `coopsim eval` in seconds.
//
// World: a straight two-lane road along +x (lanes at y = -1.75 and +1.75 m, road
// |y| <= 3.5 m, lane line at y = 0). All vehicles drive east at speed_mps, so relative
// positions stay fixed. CAV k (id k) is at x = -15 k. Around CAV 0 there are
// `num_vehicles` other vehicles (ids 100+) within 40 m, one hidden vehicle (id 900,
// in the evaluation area but hit by no lidar point: visible_points 0) and one far
// vehicle (id 901, 80 m ahead: outside the 51.2 m area, but seen). Clouds: a road
// grid (label road) plus a 4 x 3 grid on the roof of every vehicle within
// cloud_range_m of the CAV except 900 (label vehicle, instance = id);
// visible_points is the count of that CAV's own points on the vehicle (protocol
// visibility own_lidar), as the real generator defines it.
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/dataset/frame_record.hpp"
#include "coopsim/dataset/protocol.hpp"

namespace coopsim::dataset {

struct SyntheticSpec {
  std::string split = "test";
  std::string scenario = "synthetic";
  int num_cavs = 2;
  int num_frames = 3;
  int num_vehicles = 5;  // in [0, 8]
  double speed_mps = 10.0;
  double step_s = 0.1;
  double cloud_range_m = 100.0;
  std::uint64_t seed = 1;
  BevGrid mask_grid = BevGrid::square(100.0, 64);
};

// Builds every CAV's frames (records with clouds, and masks), in CAV-major order.
struct SyntheticFrame {
  FrameRecord record;
  FrameMasks masks;
};
std::vector<SyntheticFrame> make_synthetic_frames(const SyntheticSpec& spec);

// Writes them with DatasetWriter (plus data_protocol.yaml and manifest.json).
std::vector<SyntheticFrame> write_synthetic_dataset(const std::string& root,
                                                    const SyntheticSpec& spec);

}  // namespace coopsim::dataset
