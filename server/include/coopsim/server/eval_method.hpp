#pragma once
// The one interface `coopsim eval` scores: a method turns one frame (the ego CAV's
// record, its partners' records, the scenario's mask grid) into predicted boxes in the
// ego's lidar frame, optional BEV masks and the messages it sent. The built-in methods
// are `gt` and `gt-perturbed` (eval_gt_methods.hpp); model methods (core, early, late)
// implement the same interface in their own component and are wired in apps/cmd_eval.
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/common/bev_grid.hpp"
#include "coopsim/dataset/frame_record.hpp"
#include "coopsim/server/ap_accumulator.hpp"

namespace coopsim::server {

struct EvalFrame {
  std::string split, scenario;
  int frame = 0;
  dataset::FrameRecord ego;                  // the evaluating CAV (cloud loaded if needed)
  std::vector<dataset::FrameRecord> others;  // the other CAVs with this frame complete
  std::vector<GtBox> gt;                     // ego lidar frame, inside the evaluation area
  EvalArea area;
  BevGrid mask_grid;  // from data_protocol.yaml
  bool has_gt_masks = false;
  dataset::FrameMasks gt_masks;  // the ego's masks when has_gt_masks
};

struct SentMessage {
  std::string link;  // "sender->receiver"
  std::uint64_t bytes = 0;
};

struct MethodOutput {
  std::vector<BevBox> boxes;  // ego lidar frame, with scores
  bool has_masks = false;
  dataset::FrameMasks masks;  // on EvalFrame::mask_grid when has_masks
  std::vector<SentMessage> messages;
};

class EvalMethod {
 public:
  virtual ~EvalMethod() = default;
  virtual std::string name() const = 0;
  // Its settings as a JSON object text, copied into eval.json.
  virtual std::string settings_json() const { return "{}"; }
  // False lets the runner skip reading point clouds (ground-truth methods).
  virtual bool needs_clouds() const { return true; }
  virtual MethodOutput infer(const EvalFrame& frame) = 0;
};

}  // namespace coopsim::server
