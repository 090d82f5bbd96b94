#pragma once
// The model methods of `coopsim eval` (none, early, late, fcooper, core, core_norecon)
// behind the server's EvalMethod interface. It lives in apps/ because it is the one
// place allowed to see both sides: server/ must not know torch and core_model/ need
// not know the scorer, so dependencies stay one-way (apps -> server, core_model).
//
// Per frame: the ego's partners are the other CAVs within comm_range_m (at most
// max_partners, nearest first: core_model::select_partners, as in training). Bytes
// per message, one message per partner -> ego link:
//   fcooper / core / core_norecon: SparseMessage::wire_bytes() of the encoded message;
//   early: the raw points, 16 bytes each (x, y, z, intensity as float32, as OPV2V);
//   late:  the partner's boxes, 32 bytes each (x, y, z, l, w, h, yaw, score float32);
//   none:  nothing sent.
// Masks: the ego's segmentation resampled by the model onto the dataset's mask grid.
#include <memory>
#include <string>

#include "coopsim/core_model/config.hpp"
#include "coopsim/server/eval_method.hpp"

namespace coopsim::core_model {
class CoreModel;
}

namespace coopsim::cli {

struct ModelMethodConfig {
  core_model::CoreConfig model;  // method, grid, ratio already applied
  std::string weights;           // checkpoint path (required)
  double comm_range_m = 70.0;
  int max_partners = 7;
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

}  // namespace coopsim::cli
