#include "coopsim/server/seg_iou.hpp"

#include "coopsim/common/error.hpp"

namespace coopsim::server {

void SegIouAccumulator::add(SegClass c, const std::uint8_t* pred, const std::uint8_t* gt,
                            std::size_t n) {
  Sums& s = sums_[scored_index(c)];
  const std::string where = std::string("segmentation IoU (") + seg_class_name(c) + ")";
  if (n == 0) throw Error(where, "empty mask");
  if (s.frames > 0 && n != s.pixels) {
    throw Error(where, "mask of " + std::to_string(n) + " pixels after masks of " +
                           std::to_string(s.pixels) + " pixels");
  }
  std::uint64_t inter = 0, uni = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool p = pred[i] != 0, g = gt[i] != 0;
    inter += p && g;
    uni += p || g;
  }
  s.inter += inter;
  s.uni += uni;
  s.pixels = n;
  ++s.frames;
}

void SegIouAccumulator::add(SegClass c, const std::vector<std::uint8_t>& pred,
                            const std::vector<std::uint8_t>& gt) {
  if (pred.size() != gt.size()) {
    throw Error(std::string("segmentation IoU (") + seg_class_name(c) + ")",
                "prediction has " + std::to_string(pred.size()) + " pixels, ground truth " +
                    std::to_string(gt.size()));
  }
  add(c, pred.data(), gt.data(), pred.size());
}

void SegIouAccumulator::add(SegClass c, const Image& pred, const Image& gt) {
  if (pred.width != gt.width || pred.height != gt.height || pred.channels != gt.channels) {
    throw Error(std::string("segmentation IoU (") + seg_class_name(c) + ")",
                "prediction is " + std::to_string(pred.width) + "x" + std::to_string(pred.height) +
                    "x" + std::to_string(pred.channels) + ", ground truth " +
                    std::to_string(gt.width) + "x" + std::to_string(gt.height) + "x" +
                    std::to_string(gt.channels));
  }
  if (pred.channels != 1) {
    throw Error(std::string("segmentation IoU (") + seg_class_name(c) + ")",
                "masks must be single-channel, got " + std::to_string(pred.channels));
  }
  add(c, pred.data, gt.data);
}

SegIouResult SegIouAccumulator::result(SegClass c) const {
  const Sums& s = sums_[scored_index(c)];
  SegIouResult r;
  r.intersection_px = s.inter;
  r.union_px = s.uni;
  r.frames = s.frames;
  if (s.frames == 0) {
    r.reason = "no masks scored";
  } else if (s.uni == 0) {
    r.reason = "class absent from prediction and ground truth in every frame";
  } else {
    r.defined = true;
    r.iou = static_cast<double>(s.inter) / static_cast<double>(s.uni);
  }
  return r;
}

}  // namespace coopsim::server
