#include <malloc.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include "coopsim/common/error.hpp"
#include "coopsim/core_model/compute_threads.hpp"
#include "model_impl.hpp"
#include "ops.hpp"
#include "sparse_fusion.hpp"

namespace coopsim::core_model {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
}  // namespace

CoreModel::Impl::Impl(const CoreConfig& c) : config(c) {
  validate(c, "CoreModel");
  set_compute_threads(c.threads);  // torch and OpenBLAS from one budget
  // Softmax confidences and masked products underflow into denormals, which x86 handles
  // ~100x slower; flushing them to zero changes no result that matters.
  at::globalContext().setFlushDenormal(true);
  // glibc returns every block over 128 KiB to the kernel on free, so each frame's
  // feature maps were fresh pages to fault in and zero: measured 136 ms instead of
  // 20 ms for fuse() with 2 partners. Keep freed blocks up to 32 MiB in the heap.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
  // COOPSIM_DENSE_FUSION=1: the dense path, so that a run, eval or bench can be
  // repeated with it by the same binary and compared (tests set the member).
  const char* dense = std::getenv("COOPSIM_DENSE_FUSION");
  dense_fusion = dense != nullptr && std::string(dense) == "1";
  torch::manual_seed(c.seed);
  net = CoreNet(c);
  net->eval();
  anchors = make_anchors(c.bev.grid, c.net.feature_stride(), c.detection);
}

BevGrid CoreModel::Impl::feature_grid() const {
  BevGrid g = config.bev.grid;
  g.cell_m *= config.net.feature_stride();
  return g;
}

BevGrid CoreModel::Impl::message_grid() const {
  BevGrid g = feature_grid();
  g.cell_m *= config.net.compressor_stride;
  return g;
}

CoreModel::Impl::Received CoreModel::Impl::receive(const torch::Tensor& grids,
                                                   const torch::Tensor& sent_masks,
                                                   const std::vector<Rigid2>& rel) {
  if (grids.size(0) == 0) return {};
  // Warp the message itself (Sec. 3.3: I_j->i = Gamma(I_j^down)), then decompress in the
  // ego frame: C' channels on the coarse grid make the sampling ~8x cheaper. The mask
  // rides along as one more channel, so it gets exactly the features' sampling.
  const int64_t Cm = grids.size(1);
  const torch::Tensor warped =
      warp_features(torch::cat({grids, sent_masks}, 1), rel, message_grid());
  // Cells below kMaskFloor count as unsent (ops.hpp).
  torch::Tensor valid = warped.narrow(1, Cm, 1);
  valid = valid * (valid >= kMaskFloor);
  const int s = config.net.compressor_stride;
  // The decompressor is per cell (pointwise + pixel shuffle): a message cell becomes
  // s x s feature cells, and so does its mask.
  if (s > 1) valid = valid.repeat_interleave(s, 2).repeat_interleave(s, 3);
  return {net->decompressor->forward(warped.narrow(1, 0, Cm)) * valid, valid};
}

Heads CoreModel::Impl::heads(const torch::Tensor& fused, bool with_recon) {
  Heads h;
  std::tie(h.cls, h.reg) = net->det->forward(fused);
  h.seg = net->seg->forward(fused);
  if (with_recon && net->recon) h.recon = net->recon->forward(fused);
  return h;
}

torch::Tensor CoreModel::Impl::fuse_partners(const torch::Tensor& feats, const Pose& ego_pose,
                                             const std::vector<SparseMessage>& partners,
                                             StageTimings* timings) {
  auto t0 = Clock::now();
  Received received;
  // Inference takes the sparse path (sparse_fusion.hpp: the same function on the cells
  // that carry partner data) unless dense_fusion asks for the dense formulation.
  const bool sparse = !dense_fusion && sparse_receive_applies(*net, config.net.compressor_stride);
  SparseReceived sparse_received;
  if (net->sends_features() && !partners.empty()) {
    const int Cm = config.net.message_channels;
    const int64_t h = feats.size(2) / config.net.compressor_stride;
    const int64_t w = feats.size(3) / config.net.compressor_stride;
    std::vector<torch::Tensor> grids, sent;
    std::vector<Rigid2> rel;
    for (const SparseMessage& msg : partners) {
      const std::string where =
          "CoreModel::fuse: message of sender " + std::to_string(msg.sender_id);
      msg.validate(where);
      if (msg.channels != Cm || msg.rows != h || msg.cols != w)
        throw Error(where, "grid " + std::to_string(msg.channels) + "x" + std::to_string(msg.rows) +
                               "x" + std::to_string(msg.cols) + " does not match the model's " +
                               std::to_string(Cm) + "x" + std::to_string(h) + "x" +
                               std::to_string(w));
      const std::vector<float> values = msg.values();
      const int64_t n = static_cast<int64_t>(msg.points());
      std::vector<int64_t> idx(msg.cell_indices.begin(), msg.cell_indices.end());
      // The sparse receiver reads cell-major rows (the message's own layout), the dense
      // one channel planes.
      torch::Tensor grid = sparse ? torch::zeros({h * w, Cm}) : torch::zeros({Cm, h * w});
      torch::Tensor mask = torch::zeros({1, h * w});
      if (n > 0) {
        const torch::Tensor rows =
            torch::from_blob(const_cast<float*>(values.data()), {n, Cm}, torch::kFloat32);
        const torch::Tensor it = torch::from_blob(idx.data(), {n}, torch::kLong);
        if (sparse)
          grid.index_copy_(0, it, rows);
        else
          grid.index_copy_(1, it, rows.t());
        mask.index_fill_(1, it, 1.0);
      }
      grids.push_back(sparse ? grid : grid.view({Cm, h, w}));
      sent.push_back(mask.view({1, h, w}));
      rel.push_back(relative_pose(ego_pose, msg.sender_pose));
    }
    if (sparse) {
      sparse_received = receive_sparse(*net->decompressor, torch::stack(grids), torch::stack(sent),
                                       rel, message_grid());
      if (!net->collab)  // the other fusion modules take receive()'s dense maps
        received = {densify(sparse_received, feats.size(1)), sparse_received.valid};
    } else {
      received = receive(torch::stack(grids), torch::stack(sent), rel);
    }
  }
  if (timings) timings->decompress_warp_ms = ms_since(t0);
  t0 = Clock::now();
  torch::Tensor fused = sparse && net->collab && !sparse_received.partners.empty()
                            ? collaborate_sparse(*net->collab, feats, sparse_received)
                            : net->fuse(feats, received.features, received.valid);
  if (timings) timings->fuse_ms = ms_since(t0);
  return fused;
}

CoreModel::CoreModel(const CoreConfig& config) : impl_(std::make_unique<Impl>(config)) {}
CoreModel::~CoreModel() = default;
const CoreConfig& CoreModel::config() const {
  return impl_->config;
}

Encoded CoreModel::encode(const PointCloud& cloud, const Pose& pose, std::uint32_t sender_id,
                          std::uint64_t step) {
  Impl& m = *impl_;
  torch::NoGradGuard no_grad;
  Encoded out;
  auto t0 = Clock::now();
  const BevImage bev = voxelize(cloud, m.config.bev);
  out.timings.bev_ms = ms_since(t0);

  t0 = Clock::now();
  auto frame = std::make_shared<EncodedFrame>();
  const torch::Tensor bev_t = to_tensor(bev);
  frame->features = m.net->encoder->forward(bev_t);
  frame->pose = pose;
  out.timings.encode_ms = ms_since(t0);

  SparseMessage& msg = out.message;
  msg.sender_id = sender_id;
  msg.step = step;
  msg.sender_pose = pose;
  msg.quant = m.config.compression.quant;
  if (m.net->sends_features()) {
    t0 = Clock::now();
    const torch::Tensor grid = m.net->compressor->forward(frame->features)[0];  // [C',h,w]
    // The uniform draw of cells is seeded by (model seed, sender, step): the same
    // message whatever thread or process encodes it.
    const std::uint64_t draw_seed = (m.config.seed * 0x9E3779B97F4A7C15ULL) ^
                                    (static_cast<std::uint64_t>(sender_id) << 40) ^ step;
    // Only cells where this agent's lidar saw something are candidates (ops.hpp).
    const int stride = m.config.net.feature_stride() * m.config.net.compressor_stride;
    const torch::Tensor valid = valid_cells(bev_t, stride)[0];
    const torch::Tensor cells =
        m.config.method == Method::kWhere2comm
            ? confidence_cells(
                  m.net->message_confidence(frame->features, m.config.net.compressor_stride)[0],
                  m.config.compression.confidence_threshold, valid)
            : select_cells(grid, m.config.compression, draw_seed, valid);
    const torch::Tensor values =
        grid.flatten(1).index_select(1, cells).t().contiguous();  // [points, C']
    msg.rows = static_cast<std::uint16_t>(grid.size(1));
    msg.cols = static_cast<std::uint16_t>(grid.size(2));
    msg.channels = static_cast<std::uint16_t>(grid.size(0));
    const BevGrid& g = m.config.bev.grid;
    msg.x_min_m = static_cast<float>(g.x_min_m);
    msg.y_min_m = static_cast<float>(g.y_min_m);
    msg.cell_m = static_cast<float>(g.cell_m * m.config.net.feature_stride() *
                                    m.config.net.compressor_stride);
    // Fraction of the whole grid sent: K x R x (valid cells / all cells).
    msg.ratio = static_cast<float>(cells.numel()) / static_cast<float>(msg.rows * msg.cols);
    const int64_t* ci = cells.data_ptr<int64_t>();
    msg.cell_indices.assign(ci, ci + cells.numel());
    const float* v = values.data_ptr<float>();
    msg.set_values(std::vector<float>(v, v + values.numel()));
    out.timings.compress_ms = ms_since(t0);
  }
  out.features = std::move(frame);
  return out;
}

Encoded CoreModel::encode_early(const PointCloud& cloud, const Pose& pose,
                                const std::vector<PosedCloud>& partners) {
  return encode(merge_clouds(cloud, pose, partners), pose);
}

Perception CoreModel::fuse(const Encoded& ego, const std::vector<SparseMessage>& partners,
                           const BevGrid* mask_grid) {
  Impl& m = *impl_;
  if (!ego.features) throw Error("CoreModel::fuse", "ego features missing (call encode first)");
  torch::NoGradGuard no_grad;
  Perception p;
  p.timings = ego.timings;
  const torch::Tensor fused =
      m.fuse_partners(ego.features->features, ego.features->pose, partners, &p.timings);
  if (m.net->sends_features()) p.partners_used = static_cast<int>(partners.size());

  auto t0 = Clock::now();
  const Heads h = m.heads(fused, false);
  const torch::Tensor scores = torch::sigmoid(h.cls).flatten().contiguous();
  const torch::Tensor codes =
      h.reg.view({m.config.detection.anchors_per_cell(), kBoxCode, h.reg.size(2), h.reg.size(3)})
          .permute({0, 2, 3, 1})
          .contiguous();
  p.mask_grid = mask_grid ? *mask_grid : m.config.bev.grid;
  torch::Tensor logits = h.seg;
  if (mask_grid) logits = resample(logits, m.config.bev.grid, *mask_grid);
  // Plain argmax over the 4 class planes (aten's argmax over dim 1 cost ~10 ms).
  const torch::Tensor lg = logits.contiguous();
  const int64_t plane = lg.size(2) * lg.size(3);
  const float* lv = lg.data_ptr<float>();
  p.seg_labels.assign(plane, 0);
  for (int64_t i = 0; i < plane; ++i) {
    float best = lv[i];
    for (int k = 1; k < kSegClasses; ++k)
      if (lv[k * plane + i] > best)
        best = lv[k * plane + i], p.seg_labels[i] = static_cast<std::uint8_t>(k);
  }
  p.timings.heads_ms = ms_since(t0);

  t0 = Clock::now();
  p.boxes = decode_detections(m.anchors, scores.data_ptr<float>(), codes.data_ptr<float>(),
                              m.config.detection);
  p.timings.nms_ms = ms_since(t0);
  return p;
}

std::vector<std::uint8_t> Perception::mask(SegClass c) const {
  std::vector<std::uint8_t> out(seg_labels.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = seg_labels[i] == seg_label(c) ? 1 : 0;
  return out;
}

std::size_t drop_boxes_on_own_body(std::vector<BevBox>& boxes, const BevBox& own, double iou) {
  const std::size_t before = boxes.size();
  boxes.erase(std::remove_if(boxes.begin(), boxes.end(),
                             [&](const BevBox& b) { return bev_iou(b, own) > iou; }),
              boxes.end());
  return before - boxes.size();
}

std::vector<BevBox> late_fuse(const Pose& ego_pose, const std::vector<BevBox>& ego_boxes,
                              const std::vector<std::pair<Pose, std::vector<BevBox>>>& partners,
                              const DetectionConfig& d) {
  std::vector<BevBox> all = ego_boxes;
  for (const auto& [pose, boxes] : partners) {
    const Rigid2 r = relative_pose(pose, ego_pose);
    const double dyaw = std::atan2(r.s, r.c);
    for (BevBox b : boxes) {
      const double x = b.x_m, y = b.y_m;
      b.x_m = r.c * x - r.s * y + r.tx;
      b.y_m = r.s * x + r.c * y + r.ty;
      b.z_m += pose.z_m - ego_pose.z_m;
      b.yaw_rad = wrap_angle_rad(b.yaw_rad + dyaw);
      all.push_back(b);
    }
  }
  std::vector<BevBox> out;
  for (int k : rotated_nms(all, d.nms_iou)) out.push_back(all[k]);
  return out;
}

}  // namespace coopsim::core_model
