#pragma once
// The one adapter between core_model's plain types and comm's wire messages: sparse
// features, boxes, poses, segmentation RLE. Nothing else in agent/ converts.
#include <cstdint>
#include <vector>

#include "coopsim/comm/messages.hpp"
#include "coopsim/common/bev_box.hpp"
#include "coopsim/common/geometry.hpp"
#include "coopsim/common/point_cloud.hpp"
#include "coopsim/core_model/message.hpp"

namespace coopsim::agent {

comm::WirePose to_wire(const Pose& p);
Pose from_wire(const comm::WirePose& p);

// SparseMessage -> FeatureMsg (values copied as they are quantized: fp16 bits
// little-endian with scale 1, or int8 with the per-channel scales).
comm::FeatureMsg to_feature_msg(const core_model::SparseMessage& m, const std::string& sender);
// A validated FeatureMsg -> SparseMessage for CoreModel::fuse; throws coopsim::Error when
// the grid does not fit a SparseMessage (e.g. > 65535 rows): the caller drops it.
core_model::SparseMessage from_feature_msg(const comm::FeatureMsg& m, std::uint32_t sender_id);

// Keeps every k-th cell so that at most `keep` cells remain (the sender's spatial
// ratio lowered to fit a byte budget); updates ratio.
void thin_message(core_model::SparseMessage& m, size_t keep);

comm::WireBox to_wire(const BevBox& b);
BevBox from_wire(const comm::WireBox& b);
std::vector<comm::WireBox> to_wire(const std::vector<BevBox>& boxes);
std::vector<BevBox> from_wire(const std::vector<comm::WireBox>& boxes);

// Run-length encoding of a binary mask (non-zero = 1), runs start with zeros.
comm::SegmentationRle encode_rle(const std::vector<std::uint8_t>& mask, std::uint32_t rows,
                                 std::uint32_t cols, std::uint8_t class_id);
// Throws coopsim::Error when the runs do not sum to rows * cols.
std::vector<std::uint8_t> decode_rle(const comm::SegmentationRle& rle);

// The late baseline's message: a sender's detections in its sensor frame.
comm::BoxesMsg to_boxes_msg(const std::vector<BevBox>& boxes, const Pose& pose,
                            const std::string& agent, std::int64_t step);

// Raw points for the early baseline (x, y, z only; labels are not sent).
comm::PointsMsg to_points_msg(const PointCloud& cloud, const Pose& pose, const std::string& agent,
                              std::int64_t step);
PointCloud from_points_msg(const comm::PointsMsg& m);

}  // namespace coopsim::agent
