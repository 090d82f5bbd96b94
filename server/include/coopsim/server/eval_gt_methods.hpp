#pragma once
// Ground-truth methods for `coopsim eval`: they check the scoring pipeline end to end
// with answers known in advance.
//
//   gt:           the GT boxes (score 1) and the GT masks: AP 1 and IoU 1 by definition.
//   gt-perturbed: a seeded, documented degradation of the GT, per frame:
//     1. drop exactly round(drop_fraction * n) of the n visible GT boxes in the
//        evaluation area (a seeded shuffle picks which); invisible boxes pass through
//        (the scorer ignores them);
//     2. add N(0, position_sigma_m) to x and y and N(0, yaw_sigma_rad) to the yaw of
//        each kept box; scores uniform in [0.5, 1);
//     3. add false_positives_per_frame boxes of 4.5 x 1.8 m, centre uniform in the
//        evaluation area, yaw uniform, score uniform in [0, 0.5): below every kept box,
//        so with no noise they lower precision only after full recall and VOC AP is
//        unchanged;
//     4. masks: road and lane are the GT masks; vehicle is re-rendered from the
//        perturbed boxes on the mask grid.
//   With only dropping, every kept box is a TP at precision 1: AP = kept / visible.
//   The random stream of a frame depends on (seed, scenario, frame) only, not on the
//   order frames are evaluated in.
#include <cstdint>

#include "coopsim/server/eval_method.hpp"

namespace coopsim::server {

class GtMethod : public EvalMethod {
 public:
  std::string name() const override { return "gt"; }
  bool needs_clouds() const override { return false; }
  MethodOutput infer(const EvalFrame& frame) override;
};

struct PerturbConfig {
  std::uint64_t seed = 1;
  double drop_fraction = 0.0;         // [0, 1]
  double position_sigma_m = 0.0;      // >= 0
  double yaw_sigma_rad = 0.0;         // >= 0
  int false_positives_per_frame = 0;  // [0, 1000]
};

class GtPerturbedMethod : public EvalMethod {
 public:
  explicit GtPerturbedMethod(PerturbConfig config);  // Error on values outside the limits
  std::string name() const override { return "gt-perturbed"; }
  std::string settings_json() const override;
  bool needs_clouds() const override { return false; }
  MethodOutput infer(const EvalFrame& frame) override;

 private:
  PerturbConfig config_;
};

}  // namespace coopsim::server
