#include "sparse_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "coopsim/common/cpu_isa.hpp"
#include "coopsim/common/error.hpp"
#include "ops.hpp"

namespace coopsim::core_model {

namespace F = torch::nn::functional;

namespace {

// relu(BN(x W^T + b)) for cell-major x [n,in] with BN in eval mode folded into the GEMM:
// alpha = gamma / sqrt(var + eps), shift = beta - mean alpha (what aten's inference BN
// applies per channel). The 1x1 convs of these modules are per cell, so on a subset of
// cells they give the dense map's values there (up to the GEMM's summation order).
torch::Tensor pointwise_bn_relu(const torch::Tensor& x, const PointwiseImpl& pw,
                                const torch::nn::BatchNorm2dImpl& bn) {
  const torch::Tensor alpha = bn.weight / torch::sqrt(bn.running_var + bn.options.eps());
  torch::Tensor shift = bn.bias - bn.running_mean * alpha;
  if (pw.bias.defined()) shift = shift + pw.bias * alpha;
  const torch::Tensor w = pw.weight * alpha.unsqueeze(1);  // [out,in]
  return torch::addmm(shift, x, w.t()).relu_();
}

// Weights of CollaborationImpl on one partner's cells, in the layouts the loop reads.
struct CollabTerms {
  int64_t C = 0, H = 0, W = 0, l = 0;
  const float* E = nullptr;        // [H*W][2C]: W1_ego I_i + b1, cell-major
  const float* request = nullptr;  // [H*W]: R_i = 1 - P_i
  const float* conf1_b = nullptr;  // [C/2]
  const float* conf2_w = nullptr;  // [2][C/2]
  const float* conf2_b = nullptr;  // [2]
  const float* w2_b = nullptr;     // [C]
  const float* taps = nullptr;     // [l*l][2C]: DConv weight [C,2,l,l] as w[c,k,dy,dx] at 2c+k
  const float* dconv_b = nullptr;  // [C]
};

// One partner's term of f_COL at its cells, accumulated into sum [H*W][C] (update_j x
// valid_j, cell-major: a channel-major sum's 32 writes per cell, 64 KiB apart, fell in
// one cache set and cost ~400 ns a cell) and present [H*W] (valid_j). G [n][C/2 + 2C + C] holds the
// partner's 1x1 products without biases: conf1 I_j, W1_partner I_j, W2 I_j. Per cell:
// P_j = softmax(conf2 relu(conf1 I_j + b))[object], M = R_i P_j, the DConv of
// a = E + W1_partner I_j over the l x l neighbourhood (a neighbour off S_j has I_j = 0, so
// a = E there; outside the grid a = 0, the dense path's zero padding), and
// update = DConv(a) * (W2 I_j + b) * M, as CollaborationImpl::forward; row_of [H*W] is
// the row of G of each cell of S_j and -1 elsewhere.
template <int kC>  // C at compile time (the accumulators stay in registers), 0: t.C
__attribute__((always_inline)) inline void collaborate_cells_body(
    const CollabTerms& t, const int64_t* cells, const float* valid, int64_t n, const float* G,
    const int32_t* row_of, float* sum, float* present) {
  const int64_t C = kC > 0 ? kC : t.C, C2 = 2 * C, half = C / 2, p = t.l / 2;
  const int64_t Gw = half + C2 + C;
  constexpr int64_t kBuf = kC > 0 ? 2 * kC : 1;
  float fixed_acc[kBuf], fixed_hid[kBuf];
  std::vector<float> acc_buf, hid_buf;
  if (kC == 0) acc_buf.resize(static_cast<size_t>(C2)), hid_buf.resize(static_cast<size_t>(half));
  float* __restrict acc = kC > 0 ? fixed_acc : acc_buf.data();
  float* __restrict hid = kC > 0 ? fixed_hid : hid_buf.data();
  for (int64_t i = 0; i < n; ++i) {
    const int64_t cell = cells[i], y = cell / t.W, x = cell % t.W;
    const float* g = G + i * Gw;
    for (int64_t k = 0; k < half; ++k) hid[k] = std::max(g[k] + t.conf1_b[k], 0.0f);
    float l0 = t.conf2_b[0], l1 = t.conf2_b[1];
    for (int64_t k = 0; k < half; ++k)
      l0 += t.conf2_w[k] * hid[k], l1 += t.conf2_w[half + k] * hid[k];
    const float top = std::max(l0, l1), e0 = std::exp(l0 - top), e1 = std::exp(l1 - top);
    const float mask = t.request[cell] * (e1 / (e0 + e1));
    for (int64_t k = 0; k < C2; ++k) acc[k] = 0.0f;
    for (int64_t dy = 0; dy < t.l; ++dy) {
      const int64_t yy = y + dy - p;
      if (yy < 0 || yy >= t.H) continue;
      for (int64_t dx = 0; dx < t.l; ++dx) {
        const int64_t xx = x + dx - p;
        if (xx < 0 || xx >= t.W) continue;
        const int64_t nb = yy * t.W + xx;
        const float* __restrict e = t.E + nb * C2;
        const float* __restrict w = t.taps + (dy * t.l + dx) * C2;
        const int32_t r = row_of[nb];
        if (r < 0) {
          for (int64_t k = 0; k < C2; ++k) acc[k] += w[k] * e[k];
        } else {
          const float* __restrict q = G + r * Gw + half;
          for (int64_t k = 0; k < C2; ++k) acc[k] += w[k] * (e[k] + q[k]);
        }
      }
    }
    const float v = valid[i];
    const float* w2 = g + half + C2;
    for (int64_t c = 0; c < C; ++c) {
      const float d = t.dconv_b[c] + acc[2 * c] + acc[2 * c + 1];
      sum[cell * C + c] += d * (w2[c] + t.w2_b[c]) * mask * v;
    }
    present[cell] += v;
  }
}

// One body, compiled for each CPU level that cpu_isa_in_use() may pick (as raycast's
// passes): the C = 32 accumulators fit the AVX-512 / AVX2 registers.
#define COOPSIM_COLLAB_CELLS(NAME, TARGET)                                                    \
  TARGET void NAME(const CollabTerms& t, const int64_t* cells, const float* valid, int64_t n, \
                   const float* G, const int32_t* row_of, float* sum, float* present) {       \
    if (t.C == 32)                                                                            \
      collaborate_cells_body<32>(t, cells, valid, n, G, row_of, sum, present);                \
    else                                                                                      \
      collaborate_cells_body<0>(t, cells, valid, n, G, row_of, sum, present);                 \
  }
COOPSIM_COLLAB_CELLS(collaborate_cells_portable, )
COOPSIM_COLLAB_CELLS(collaborate_cells_avx2, __attribute__((target("arch=x86-64-v3"))))
COOPSIM_COLLAB_CELLS(collaborate_cells_avx512,
                     __attribute__((target("avx512f,avx512bw,avx512dq,avx512vl,avx2,fma,bmi2"))))
#undef COOPSIM_COLLAB_CELLS

void collaborate_cells(const CollabTerms& t, const int64_t* cells, const float* valid, int64_t n,
                       const float* G, const int32_t* row_of, float* sum, float* present) {
  static const CpuIsa isa = cpu_isa_in_use();
  switch (isa) {
    case CpuIsa::kAvx512:
      return collaborate_cells_avx512(t, cells, valid, n, G, row_of, sum, present);
    case CpuIsa::kAvx2:
      return collaborate_cells_avx2(t, cells, valid, n, G, row_of, sum, present);
    case CpuIsa::kPortable:
      break;
  }
  collaborate_cells_portable(t, cells, valid, n, G, row_of, sum, present);
}

// grid_sample (bilinear, zeros outside, align_corners false: x_pix = ((x + 1) w - 1) / 2)
// of a cell-major map [h*w][Cm] at normalized points pts [n][2] -> out [n][Cm], corners
// weighed and summed in grid_sample's order. Cell-major rows make each corner one run
// of Cm floats; grid_sample on the channel-major map read Cm scattered planes per corner.
void sample_cells(const float* map, int64_t h, int64_t w, int64_t Cm, const float* pts, int64_t n,
                  float* out) {
  for (int64_t i = 0; i < n; ++i) {
    const float ix = ((pts[2 * i] + 1) * static_cast<float>(w) - 1) / 2;
    const float iy = ((pts[2 * i + 1] + 1) * static_cast<float>(h) - 1) / 2;
    const float fx = std::floor(ix), fy = std::floor(iy);
    const int64_t x0 = static_cast<int64_t>(fx), y0 = static_cast<int64_t>(fy);
    const float wx1 = ix - fx, wx0 = (fx + 1) - ix, wy1 = iy - fy, wy0 = (fy + 1) - iy;
    float* __restrict o = out + i * Cm;
    for (int64_t c = 0; c < Cm; ++c) o[c] = 0.0f;
    const int64_t ys[4] = {y0, y0, y0 + 1, y0 + 1}, xs[4] = {x0, x0 + 1, x0, x0 + 1};
    const float ws[4] = {wx0 * wy0, wx1 * wy0, wx0 * wy1, wx1 * wy1};
    for (int k = 0; k < 4; ++k) {
      if (ys[k] < 0 || ys[k] >= h || xs[k] < 0 || xs[k] >= w) continue;
      const float* __restrict v = map + (ys[k] * w + xs[k]) * Cm;
      for (int64_t c = 0; c < Cm; ++c) o[c] += ws[k] * v[c];
    }
  }
}

}  // namespace

bool sparse_receive_applies(const CoreNetImpl& net, int compressor_stride) {
  return !net.is_training() && compressor_stride == 1 && !torch::GradMode::is_enabled();
}

SparseReceived receive_sparse(DecompressorImpl& dec, const torch::Tensor& grids,
                              const torch::Tensor& sent_masks,
                              const std::vector<Rigid2>& ego_to_partner, const BevGrid& grid) {
  SparseReceived r;
  const int64_t J = grids.size(0), Cm = grids.size(2), h = sent_masks.size(2),
                w = sent_masks.size(3);
  r.H = h, r.W = w;
  if (J == 0) return r;
  if (static_cast<int64_t>(ego_to_partner.size()) != J)
    throw Error("receive_sparse", "one relative pose per partner message needed");
  const torch::Tensor maps = grids.contiguous();
  // The mask alone through the same affine_grid + grid_sample as receive()'s cat of
  // features and mask: grid_sample's interpolation weights are per output cell, the
  // same for every channel, so this is receive()'s mask channel bit for bit (and the
  // floor below flips no cell).
  std::vector<torch::Tensor> thetas;
  for (const Rigid2& rel : ego_to_partner) thetas.push_back(warp_theta(rel, grid));
  const torch::Tensor sampling = F::affine_grid(torch::stack(thetas), {J, 1, h, w}, false);
  const auto opts = F::GridSampleFuncOptions()
                        .mode(torch::kBilinear)
                        .padding_mode(torch::kZeros)
                        .align_corners(false);
  torch::Tensor valid = F::grid_sample(sent_masks, sampling, opts);
  valid = valid * (valid >= kMaskFloor);
  r.valid = valid;
  const auto& up = *dec.up;
  for (int64_t j = 0; j < J; ++j) {
    SparsePartner p;
    const torch::Tensor vj = valid[j].flatten();
    p.cells = vj.nonzero().flatten();  // ascending
    p.valid = vj.index_select(0, p.cells);
    const int64_t n = p.cells.numel();
    // The features sampled at S_j only, at the mask's sampling points.
    const torch::Tensor pts = sampling[j].view({h * w, 2}).index_select(0, p.cells).contiguous();
    torch::Tensor x = torch::empty({n, Cm});  // [n,C']
    sample_cells(maps[j].data_ptr<float>(), h, w, Cm, pts.data_ptr<float>(), n,
                 x.data_ptr<float>());
    // Decompressor (stride 1: no pixel shuffle): relu(BN(up x)), relu(BN(expand .)).
    const torch::Tensor y = pointwise_bn_relu(x, *up.deconv, *up.bn);
    p.features = pointwise_bn_relu(y, *dec.expand, *dec.expand_bn).mul_(p.valid.unsqueeze(1));
    r.partners.push_back(std::move(p));
  }
  return r;
}

torch::Tensor densify(const SparseReceived& r, int64_t C) {
  const int64_t J = static_cast<int64_t>(r.partners.size()), HW = r.H * r.W;
  torch::Tensor out = torch::zeros({J, C, HW});
  for (int64_t j = 0; j < J; ++j) {
    const SparsePartner& p = r.partners[j];
    const int64_t n = p.cells.numel();
    const int64_t* cells = p.cells.data_ptr<int64_t>();
    const float* f = p.features.data_ptr<float>();  // [n,C]
    float* o = out[j].data_ptr<float>();            // [C,HW]
    // Channel by channel: each plane is written in ascending cells (index_copy_ of the
    // transposed rows wrote 32 planes 64 KiB apart per cell).
    for (int64_t c = 0; c < C; ++c)
      for (int64_t i = 0; i < n; ++i) o[c * HW + cells[i]] = f[i * C + c];
  }
  return out.view({J, C, r.H, r.W});
}

torch::Tensor collaborate_sparse(CollaborationImpl& m, const torch::Tensor& ego,
                                 const SparseReceived& r) {
  const int64_t J = static_cast<int64_t>(r.partners.size());
  if (J == 0) return ego;  // the single-agent path, bit for bit
  const int64_t C = ego.size(1), H = ego.size(2), W = ego.size(3), HW = H * W, C2 = 2 * C;
  const torch::Tensor ego_c = ego.contiguous();
  // R_i = 1 - P_i: one dense pass over the ego (the dense formulation's own op).
  const torch::Tensor request = (1.0 - m.confidence(ego_c)).flatten().contiguous();  // [HW]
  // W1 [I_i, I_j] + b = (W1_ego I_i + b) + W1_partner I_j: the ego half once per frame,
  // not once per partner, and the partner half only on S_j.
  const torch::Tensor w1 = m.w1->weight;  // [2C, 2C]
  const torch::Tensor E =
      torch::addmm(m.w1->bias, ego_c.view({C, HW}).t(), w1.narrow(1, 0, C).t());  // [HW,2C]
  // The partner's three 1x1 maps in one GEMM: [conf1; W1_partner; W2] -> [C/2 + 2C + C, C].
  const torch::Tensor wcat_t =
      torch::cat({m.conf1->weight, w1.narrow(1, C, C), m.w2->weight}, 0).t().contiguous();
  const int64_t l = m.dconv->weight.size(2);
  const torch::Tensor taps =
      m.dconv->weight.permute({2, 3, 0, 1}).reshape({l * l, C2}).contiguous();
  const torch::Tensor conf1_b = m.conf1->bias.contiguous(), conf2_w = m.conf2->weight.contiguous(),
                      conf2_b = m.conf2->bias.contiguous(), w2_b = m.w2->bias.contiguous(),
                      dconv_b = m.dconv->bias.contiguous();
  CollabTerms t;
  t.C = C, t.H = H, t.W = W, t.l = l;
  t.E = E.data_ptr<float>(), t.request = request.data_ptr<float>();
  t.conf1_b = conf1_b.data_ptr<float>(), t.conf2_w = conf2_w.data_ptr<float>();
  t.conf2_b = conf2_b.data_ptr<float>(), t.w2_b = w2_b.data_ptr<float>();
  t.taps = taps.data_ptr<float>(), t.dconv_b = dconv_b.data_ptr<float>();
  torch::Tensor sum = torch::zeros({HW, C});  // sum_j update_j * valid_j, cell-major
  torch::Tensor present = torch::zeros({HW});
  std::vector<int32_t> row_of(static_cast<size_t>(HW), -1);
  for (const SparsePartner& p : r.partners) {
    const int64_t n = p.cells.numel();
    if (n == 0) continue;
    const torch::Tensor G = p.features.mm(wcat_t);  // [n, C/2 + 2C + C]
    const int64_t* cells = p.cells.data_ptr<int64_t>();
    for (int64_t i = 0; i < n; ++i) row_of[cells[i]] = static_cast<int32_t>(i);
    collaborate_cells(t, cells, p.valid.contiguous().data_ptr<float>(), n, G.data_ptr<float>(),
                      row_of.data(), sum.data_ptr<float>(), present.data_ptr<float>());
    for (int64_t i = 0; i < n; ++i) row_of[cells[i]] = -1;
  }
  // ego + sum / max(present, 1): where no partner has data, ego + 0 / 1 = ego exactly.
  // Tiles of 16 cells turn the cell-major sum into the channel-major output a cache line
  // per channel at a time.
  torch::Tensor out = torch::empty_like(ego_c);
  float* __restrict o = out.data_ptr<float>();
  const float* __restrict e = ego_c.data_ptr<float>();
  const float* __restrict sm = sum.data_ptr<float>();
  const float* __restrict pr = present.data_ptr<float>();
  constexpr int64_t kTile = 16;
  float den[kTile];
  for (int64_t t0 = 0; t0 < HW; t0 += kTile) {
    const int64_t m = std::min(kTile, HW - t0);
    for (int64_t i = 0; i < m; ++i) den[i] = std::max(pr[t0 + i], 1.0f);
    for (int64_t c = 0; c < C; ++c)
      for (int64_t i = 0; i < m; ++i)
        o[c * HW + t0 + i] = e[c * HW + t0 + i] + sm[(t0 + i) * C + c] / den[i];
  }
  return out;
}

}  // namespace coopsim::core_model
