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
#include <memory>
#include <string>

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
};

class ModelEvalMethod : public server::EvalMethod {
 public:
  // Loads the checkpoint; Error (naming the file and the differing keys) when it
  // does not fit the config.
  explicit ModelEvalMethod(const ModelMethodConfig& config);
  ~ModelEvalMethod() override;
  std::string name() const override;
  std::string settings_json() const override;
  server::MethodOutput infer(const server::EvalFrame& frame) override;

 private:
  ModelMethodConfig config_;
  std::unique_ptr<core_model::CoreModel> model_;
};

}  // namespace coopsim::jobs
