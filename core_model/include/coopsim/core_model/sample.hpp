#pragma once
// In-memory training samples and the source the trainer reads them from. The dataset
// reader (OPV2V layout) adapts to SampleSource; tests use VectorSampleSource.
#include <cstdint>
#include <vector>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/common/geometry.hpp"
#include "coopsim/common/point_cloud.hpp"

namespace coopsim::core_model {

struct TrainingSample {
  PointCloud ego_cloud;                    // ego sensor frame
  Pose ego_pose;                           // sensor pose in the world frame
  std::vector<PointCloud> partner_clouds;  // each in its own sensor frame
  std::vector<Pose> partner_poses;         // same length as partner_clouds
  std::vector<BevBox> gt_boxes;            // ego sensor frame
  // SegClass per cell of the BEV input grid ([row][col]); empty: no segmentation loss.
  std::vector<std::uint8_t> seg_labels;
};

class SampleSource {
 public:
  virtual ~SampleSource() = default;
  virtual std::size_t size() const = 0;
  // Throws coopsim::Error for an unreadable sample (the trainer stops and names it).
  virtual TrainingSample sample(std::size_t index) const = 0;
};

class VectorSampleSource : public SampleSource {
 public:
  explicit VectorSampleSource(std::vector<TrainingSample> samples) : samples_(std::move(samples)) {}
  std::size_t size() const override { return samples_.size(); }
  TrainingSample sample(std::size_t i) const override { return samples_.at(i); }

 private:
  std::vector<TrainingSample> samples_;
};

}  // namespace coopsim::core_model
