#pragma once
// The OPV2V-layout dataset (dataset/) as a training SampleSource: one sample per
// (frame, CAV as ego), read from disk on demand so a split of several GB of clouds is
// never held in memory (the index keeps names and ids only).
//
// A sample of ego CAV e at frame f:
//   ego_cloud / ego_pose   e's cloud and lidar pose;
//   partners               the other CAVs with frame f complete whose lidar is within
//                          comm_range_m of e's (2D), at most max_partners, nearest
//                          first (select_partners; `coopsim eval` uses the same rule);
//   gt_boxes               the scene rule (dataset/scene_ground_truth.hpp): vehicles
//                          the ego's or a partner's lidar hit, in e's lidar frame,
//                          centre inside the BEV grid: what the scorer scores, so
//                          training asks for nothing the sample's inputs cannot show;
//   seg_labels             e's road/lane/vehicle masks resampled (nearest cell
//                          centre) from the scenario's mask grid onto the BEV grid;
//                          priority vehicle > lane > road. BEV cells outside the mask
//                          grid are background. Empty when the frame has no masks.
// The holistic reconstruction target is built from these clouds by the trainer
// (holistic_bev over ego + partners).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/common/bev_grid.hpp"
#include "coopsim/common/geometry.hpp"
#include "coopsim/common/image.hpp"
#include "coopsim/common/partners.hpp"
#include "coopsim/core_model/sample.hpp"

namespace coopsim::core_model {

struct DatasetSourceConfig {
  std::vector<std::string> roots;  // dataset folders (OPV2V layout), concatenated
  std::string split = "train";
  double comm_range_m = PartnerRule::kDefaultRangeM;  // common/partners.hpp's rule
  int max_partners = PartnerRule::kDefaultMaxPartners;
  // 0: every sample; else an evenly strided subset of this many over all roots and
  // scenarios (deterministic, so every scenario stays represented).
  std::size_t max_samples = 0;
};

// The partner rule of training and evaluation (common/partners.hpp).
using ::coopsim::select_partners;

// SegClass per BEV cell ([row][col]) from 0/255 masks in PNG orientation on mask_grid.
std::vector<std::uint8_t> seg_labels_from_masks(const Image& road, const Image& lane,
                                                const Image& vehicle, const BevGrid& mask_grid,
                                                const BevGrid& bev_grid);

class DatasetSampleSource : public SampleSource {
 public:
  // Indexes the split of every root; Error when a root or the split is missing, or
  // when no complete frame is found. bev_grid: the model's input grid.
  DatasetSampleSource(const DatasetSourceConfig& config, const BevGrid& bev_grid);

  std::size_t size() const override { return items_.size(); }
  TrainingSample sample(std::size_t index) const override;
  // "root/split/scenario/cav/frame" of a sample, for messages.
  std::string describe(std::size_t index) const;

 private:
  struct Item {
    std::size_t root = 0;
    std::string scenario;
    std::int64_t ego = 0;
    int frame = 0;
    std::vector<std::int64_t> others;  // other CAVs with this frame complete
    BevGrid mask_grid;
  };
  DatasetSourceConfig config_;
  BevGrid bev_grid_;
  std::vector<Item> items_;
};

}  // namespace coopsim::core_model
