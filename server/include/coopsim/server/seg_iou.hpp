#pragma once
// BEV segmentation IoU per class, accumulated over a dataset split the usual way:
// IoU = (sum over frames of |pred AND gt|) / (sum over frames of |pred OR gt|), so big
// and small frames weigh by their pixels, not equally. A pixel is positive when its
// uint8 value is non-zero. Masks of one class must have the same size in every call;
// different sizes are a coopsim::Error (a silent crop would hide a grid mismatch).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/common/image.hpp"
#include "coopsim/common/seg_class.hpp"

namespace coopsim::server {

// The classes and their numbering: common/seg_class.hpp (background is not scored).
using coopsim::seg_class_name;
using coopsim::SegClass;
constexpr std::size_t kNumSegClasses = kNumScoredSegClasses;

struct SegIouResult {
  bool defined = false;  // false when prediction and GT were empty in every frame
  double iou = 0.0;      // 0 when undefined (never NaN)
  std::string reason;
  std::uint64_t intersection_px = 0, union_px = 0;
  std::size_t frames = 0;
};

class SegIouAccumulator {
 public:
  // Raw masks of n pixels each.
  void add(SegClass c, const std::uint8_t* pred, const std::uint8_t* gt, std::size_t n);
  void add(SegClass c, const std::vector<std::uint8_t>& pred, const std::vector<std::uint8_t>& gt);
  // Single-channel images; width, height and channels must agree.
  void add(SegClass c, const Image& pred, const Image& gt);

  SegIouResult result(SegClass c) const;

 private:
  struct Sums {
    std::uint64_t inter = 0, uni = 0;
    std::size_t frames = 0, pixels = 0;  // pixels: the size every frame must have
  };
  std::array<Sums, kNumSegClasses> sums_{};
};

}  // namespace coopsim::server
