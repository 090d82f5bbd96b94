#pragma once
// The inference API used by the agents (no torch in this header):
//
//   Encoded e = model.encode(cloud, pose, id, step);   // BEV -> f_ENC -> f_COM
//   send(e.message);                                     // plain struct, serialize()
//   Perception p = model.fuse(e, received_messages);     // decompress, warp, f_COL, heads
//
// Methods: none/early/late ignore partner messages in fuse() (early: encode_early();
// late: late_fuse() on each agent's single-agent boxes). A message whose grid does not
// match the model's is refused with coopsim::Error (the caller drops and counts it).
// Not thread-safe: one CoreModel per agent thread. Constructing one sets process-wide
// knobs: torch's thread count, flush-denormal, and glibc's mmap/trim thresholds (32 MiB /
// 256 MiB, so per-frame tensors reuse heap pages instead of faulting fresh ones).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/common/point_cloud.hpp"
#include "coopsim/core_model/bev.hpp"
#include "coopsim/core_model/config.hpp"
#include "coopsim/core_model/message.hpp"

namespace coopsim::core_model {

struct StageTimings {
  double bev_ms = 0, encode_ms = 0, compress_ms = 0, decompress_warp_ms = 0, fuse_ms = 0,
         heads_ms = 0, nms_ms = 0;
  double total_ms() const {
    return bev_ms + encode_ms + compress_ms + decompress_warp_ms + fuse_ms + heads_ms + nms_ms;
  }
};

struct EncodedFrame;  // opaque: the ego's features (a torch tensor) and pose

struct Encoded {
  std::shared_ptr<const EncodedFrame> features;
  SparseMessage message;  // empty (no points) for methods that send no features
  StageTimings timings;
};

struct Perception {
  std::vector<BevBox> boxes;             // ego frame, score-sorted, after NMS
  BevGrid mask_grid;                     // grid of seg_labels
  std::vector<std::uint8_t> seg_labels;  // SegClass per cell, [row][col]
  int partners_used = 0;
  StageTimings timings;  // encode-side stages copied from Encoded, plus fuse-side
  std::vector<std::uint8_t> mask(SegClass c) const;  // binary mask of one class
};

class CoreModel {
 public:
  explicit CoreModel(const CoreConfig& config);  // random init from config.seed
  ~CoreModel();
  CoreModel(const CoreModel&) = delete;
  CoreModel& operator=(const CoreModel&) = delete;

  const CoreConfig& config() const;
  Encoded encode(const PointCloud& cloud, const Pose& pose, std::uint32_t sender_id = 0,
                 std::uint64_t step = 0);
  // early fusion: partners' raw points merged into the ego frame before voxelization.
  Encoded encode_early(const PointCloud& cloud, const Pose& pose,
                       const std::vector<PosedCloud>& partners);
  // mask_grid: where the segmentation is reported (default: the BEV input grid).
  Perception fuse(const Encoded& ego, const std::vector<SparseMessage>& partners,
                  const BevGrid* mask_grid = nullptr);

  // Checkpoint: parameters + JSON {format_version, shape, config}. load() refuses
  // (coopsim::Error naming the file and the differing keys) a checkpoint that does not
  // fit this model's config.
  void save(const std::string& path) const;
  void load(const std::string& path);
  // Warm start from another method's checkpoint on the same grid and channels: every
  // tensor with the same name and shape is copied (none.pt gives core its encoder and
  // heads), the rest keeps its init. Returns the number copied; Error on another grid.
  std::size_t init_from(const std::string& path);

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// Removes the boxes that overlap the ego's own body (`own`, sensor frame) by more than
// `iou` (the NMS IoU): partners' lidars hit the ego, so an early or late fusion (and a
// partner's features) put a confident box on it, which no scorer counts (the ego is
// never its own target) and no planner should brake for. Returns how many it removed.
std::size_t drop_boxes_on_own_body(std::vector<BevBox>& boxes, const BevBox& own, double iou);

// late fusion: partners' boxes (each in its own sensor frame) projected to the ego
// frame, merged with the ego's and rotated-NMS'd.
std::vector<BevBox> late_fuse(const Pose& ego_pose, const std::vector<BevBox>& ego_boxes,
                              const std::vector<std::pair<Pose, std::vector<BevBox>>>& partners,
                              const DetectionConfig& d);

}  // namespace coopsim::core_model
