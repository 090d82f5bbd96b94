#pragma once
// Training-time augmentation of a whole cooperative sample (OpenCOOD's flip, rotation
// and scaling), plain C++ with no torch and no IO.
//
// One similarity A = s R(yaw) F in the ego sensor frame, F = diag(1, -1) (flip about
// the x axis) or identity, is applied consistently to every agent of the sample:
//   clouds   every agent's cloud in its own frame becomes A c (x, y and z scaled);
//   poses    the ego pose is kept; the ego-to-partner map P = W_e^-1 W_j becomes
//            A P A^-1, which is again rigid (yaw flipped, translation A t, the height
//            offset scaled), so partner world pose = W_e (A P A^-1);
//   boxes    (ego frame) centre A c, yaw flipped then rotated, l, w, h and z scaled;
//            boxes whose centre leaves the BEV grid are dropped (the dataset's rule);
//   seg      each cell takes the label of the cell under A^-1 of its centre (nearest),
//            background outside the grid.
// Points whose ego-frame position lay outside the BEV grid before are dropped: the
// ground truth covers the grid only, and a rotated grid's corners would otherwise show
// vehicles that no box labels.
#include <cstdint>

#include "coopsim/common/bev_grid.hpp"
#include "coopsim/core_model/config.hpp"
#include "coopsim/core_model/sample.hpp"

namespace coopsim::core_model {

struct Similarity2 {
  bool flip = false;     // y -> -y first
  double yaw_rad = 0.0;  // then a rotation counter-clockwise
  double scale = 1.0;    // then a uniform scale (x, y, z)
  bool identity() const { return !flip && yaw_rad == 0.0 && scale == 1.0; }
};

// The draw of sample `index` in `epoch`: a function of (seed, epoch, index) only, so a
// resumed run and any sample order see the same augmentation.
Similarity2 draw_augmentation(const TrainConfig& config, std::uint64_t epoch, std::uint64_t index);

// Applies `a` to every agent of `s` in place (see above); identity leaves `s` as is.
void augment_sample(TrainingSample& s, const Similarity2& a, const BevGrid& grid);

}  // namespace coopsim::core_model
