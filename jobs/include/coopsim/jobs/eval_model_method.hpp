#pragma once
// The model methods of `coopsim eval` (none, early, late, fcooper, core, core_norecon)
// behind the server's EvalMethod interface: the composition of core_model (inference),
// agent's wire adapter and comm (what would be sent) and server (the scorer), so
// dependencies stay one-way (server knows no torch, core_model no scorer).
//
// Per frame: the ego's partners are the other CAVs within comm_range_m (at most
// max_partners, nearest first: select_partners, as in training). Bytes per message,
// one message per partner -> ego link, are the DDS payload size of the message a run
// sends for that method (comm::wire_bytes, the one byte count of runs, eval and the
// server), with the sender named cav_<id>:
//   fcooper / core / core_norecon: the FeatureMsg of the encoded sparse message;
//   early: the PointsMsg of the partner's cloud (x, y, z float32 per point);
//   late:  the BoxesMsg of the partner's detections;
//   none:  nothing sent.
// Masks: the ego's segmentation resampled by the model onto the dataset's mask grid.
//
// Score threshold: the model's operating threshold (model.detection.score_threshold,
// 0.25) would cut the PR curve that AP integrates, and cut it where each method is
// differently confident. So the model decodes at ap_score_floor (a copy of the config
// with score_threshold = floor; NMS and the top-k are unchanged) and the scorer reports
// AP over the whole curve plus precision / recall at the operating threshold
// (operating_score_threshold()). Greedy NMS never lets a weaker box suppress a stronger
// one, so the boxes at or above the operating threshold are exactly those a decode at
// that threshold gives (unless more than 1000 candidates pass it: decode's pre-NMS cap).
//
// Late fusion: partners send what they would send on the wire, their boxes at or above
// the operating threshold (bytes counted on those); the ego keeps its own boxes down to
// the floor. So late's output at or above the operating threshold is exactly the
// deployed late fusion, and below it the curve is continued by the ego's own weak boxes
// only (partners never send weak boxes): the honest reading of "late at a floor".
// Intervals and thresholds are per method: `none` and late's ego part share the curve.
//
// The ego's own body: the scene's GT excludes the ego (it is no target of its own
// perception), but partners' lidars hit it, so their boxes (late), points (early) or
// features (intermediate) put a confident box on the ego itself, scored as a false
// positive in every partnered frame. A deployed agent knows its own pose and size and
// drops such a box (agent/ does, in runs); so does every model method here
// (core_model::drop_boxes_on_own_body, on the final
// boxes, the same rule for all methods), counted in settings_json's own_boxes_dropped.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coopsim/common/partners.hpp"
#include "coopsim/core_model/config.hpp"
#include "coopsim/server/eval_method.hpp"

namespace coopsim::core_model {
class CoreModel;
}

namespace coopsim::jobs {

struct ModelMethodConfig {
  core_model::CoreConfig model;                       // method, grid, ratio already applied
  std::string weights;                                // checkpoint path (required)
  double comm_range_m = PartnerRule::kDefaultRangeM;  // common/partners.hpp
  int max_partners = PartnerRule::kDefaultMaxPartners;
  double ap_score_floor = 0.01;  // decode threshold for AP, in [0, operating threshold]
  bool drop_own_boxes = true;    // drop boxes on the ego's own body (see above)
};

// The ego's own box in its lidar frame: its current pose (ego.ego_pose) with the size a
// record of the frame lists for it; empty when no record lists the ego (then no
// partner saw it either).
std::optional<BevBox> own_footprint(const server::EvalFrame& frame);

class ModelEvalMethod : public server::EvalMethod {
 public:
  // Loads the checkpoint; Error (naming the file and the differing keys) when it
  // does not fit the config.
  explicit ModelEvalMethod(const ModelMethodConfig& config);
  ~ModelEvalMethod() override;
  std::string name() const override;
  std::string settings_json() const override;
  server::MethodOutput infer(const server::EvalFrame& frame) override;
  double operating_score_threshold() const { return config_.model.detection.score_threshold; }

 private:
  ModelMethodConfig config_;
  std::unique_ptr<core_model::CoreModel> model_;
  std::size_t own_boxes_dropped_ = 0;
};

}  // namespace coopsim::jobs
