#include "losses.hpp"

#include "coopsim/common/error.hpp"
#include "ops.hpp"

namespace coopsim::core_model {

namespace F = torch::nn::functional;

PreparedSample prepare_sample(const CoreModel::Impl& m, const TrainingSample& s) {
  const CoreConfig& c = m.config;
  if (s.partner_clouds.size() != s.partner_poses.size())
    throw Error("TrainingSample", "partner_clouds and partner_poses differ in length");
  PreparedSample p;
  std::vector<PosedCloud> partners;
  for (size_t j = 0; j < s.partner_clouds.size(); ++j)
    partners.push_back({&s.partner_clouds[j], s.partner_poses[j]});

  if (c.method == Method::kEarly)
    p.bev_ego = to_tensor(holistic_bev(s.ego_cloud, s.ego_pose, partners, c.bev));
  else
    p.bev_ego = to_tensor(voxelize(s.ego_cloud, c.bev));
  std::vector<torch::Tensor> others;
  if (m.net->sends_features()) {
    for (const PosedCloud& pc : partners) {
      others.push_back(to_tensor(voxelize(*pc.cloud, c.bev)));
      p.ego_to_partner.push_back(relative_pose(s.ego_pose, pc.pose));
    }
  }
  p.bev_partners = others.empty()
                       ? torch::zeros({0, c.bev.channels(), c.bev.grid.rows(), c.bev.grid.cols()})
                       : torch::cat(others, 0);
  if (c.uses_recon())
    p.holistic = to_tensor(holistic_bev(s.ego_cloud, s.ego_pose, partners, c.bev));
  if (!s.seg_labels.empty()) {
    const int64_t rows = c.bev.grid.rows(), cols = c.bev.grid.cols();
    if (static_cast<int64_t>(s.seg_labels.size()) != rows * cols)
      throw Error("TrainingSample.seg_labels", "size " + std::to_string(s.seg_labels.size()) +
                                                   " != BEV grid " + std::to_string(rows) + "x" +
                                                   std::to_string(cols));
    for (std::uint8_t v : s.seg_labels)
      if (v >= kSegClasses) throw Error("TrainingSample.seg_labels", "class id out of range");
    p.seg_target = torch::from_blob(const_cast<std::uint8_t*>(s.seg_labels.data()), {1, rows, cols},
                                    torch::kUInt8)
                       .to(torch::kLong);
  }
  Targets t = assign_targets(m.anchors, s.gt_boxes, c.detection);
  p.positives = t.positives;
  p.cls_target = torch::from_blob(t.labels.data(), {static_cast<int64_t>(t.labels.size())}).clone();
  p.reg_target =
      torch::from_blob(t.reg.data(), {static_cast<int64_t>(t.labels.size()), kBoxCode}).clone();
  return p;
}

torch::Tensor focal_loss(const torch::Tensor& logits, const torch::Tensor& labels, double alpha,
                         double gamma, int positives) {
  const torch::Tensor valid = (labels >= 0).to(torch::kFloat32);
  const torch::Tensor y = labels.clamp_min(0);  // ignored anchors are weighted out below
  const torch::Tensor p = torch::sigmoid(logits);
  const torch::Tensor ce = F::binary_cross_entropy_with_logits(
      logits, y, F::BinaryCrossEntropyWithLogitsFuncOptions().reduction(torch::kNone));
  const torch::Tensor p_t = p * y + (1 - p) * (1 - y);
  const torch::Tensor alpha_t = alpha * y + (1 - alpha) * (1 - y);
  return (alpha_t * (1 - p_t).pow(gamma) * ce * valid).sum() / std::max(1, positives);
}

LossTerms forward_loss(CoreModel::Impl& m, const PreparedSample& s, double recon_weight) {
  const CoreConfig& c = m.config;
  const int64_t J = s.bev_partners.size(0);
  const torch::Tensor feats =
      m.net->encoder->forward(J > 0 ? torch::cat({s.bev_ego, s.bev_partners}, 0) : s.bev_ego);
  const torch::Tensor ego = feats.narrow(0, 0, 1);
  CoreModel::Impl::Received received;
  if (J > 0) {
    // The inference message exactly: valid cells only, the same selection, the mask
    // warped with it (model.cpp encode / fuse).
    const torch::Tensor msgs = m.net->compressor->forward(feats.narrow(0, 1, J));
    const int stride = c.net.feature_stride() * c.net.compressor_stride;
    const torch::Tensor valid = valid_cells(s.bev_partners, stride);
    const torch::Tensor sent =
        c.method == Method::kWhere2comm
            ? confidence_mask(m.net->message_confidence(feats.narrow(0, 1, J).detach(),
                                                        c.net.compressor_stride),
                              c.compression.confidence_threshold, valid)
            : selection_mask(msgs, c.compression, valid);
    received = m.receive(msgs * sent, sent, s.ego_to_partner);
  }
  const torch::Tensor fused = m.net->fuse(ego, received.features, received.valid);
  const Heads h = m.heads(fused, c.uses_recon());

  LossTerms l;
  l.fused = fused;
  const torch::Tensor logits = h.cls.flatten();
  l.cls = focal_loss(logits, s.cls_target, c.detection.focal_alpha, c.detection.focal_gamma,
                     s.positives);
  const torch::Tensor codes =
      h.reg.view({c.detection.anchors_per_cell(), kBoxCode, h.reg.size(2), h.reg.size(3)})
          .permute({0, 2, 3, 1})
          .reshape({-1, kBoxCode});
  const torch::Tensor pos = (s.cls_target > 0.5).nonzero().flatten();
  if (pos.numel() > 0) {
    l.reg =
        F::smooth_l1_loss(
            codes.index_select(0, pos), s.reg_target.index_select(0, pos),
            F::SmoothL1LossFuncOptions().reduction(torch::kSum).beta(c.detection.smooth_l1_beta)) /
        std::max(1, s.positives);
  } else {
    l.reg = codes.sum() * 0.0;
  }
  l.seg = s.seg_target.defined() ? F::cross_entropy(h.seg, s.seg_target) : h.seg.sum() * 0.0;
  l.recon = h.recon.defined() ? F::mse_loss(h.recon, s.holistic) : torch::zeros({});
  l.total = l.cls + l.reg + l.seg + recon_weight * l.recon;
  return l;
}

}  // namespace coopsim::core_model
