#include "coopsim/core_model/config.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "coopsim/common/error.hpp"
#include "coopsim/common/method_names.hpp"

namespace coopsim::core_model {

namespace {
static_assert(kModelMethodNames.size() == static_cast<std::size_t>(Method::kWhere2comm) + 1,
              "common/method_names.hpp lists one name per core_model::Method");

std::string known_model_methods() {
  std::string s;
  for (const std::string_view m : kModelMethodNames) s += (s.empty() ? "" : ", ") + std::string(m);
  return s;
}

void need(bool ok, const std::string& where, const std::string& what) {
  if (!ok) throw Error(where, what);
}

void load_grid(YamlReader r, BevGrid& g) {
  r.get("x_min_m", g.x_min_m, -1000.0, 1000.0);
  r.get("x_max_m", g.x_max_m, -1000.0, 1000.0);
  r.get("y_min_m", g.y_min_m, -1000.0, 1000.0);
  r.get("y_max_m", g.y_max_m, -1000.0, 1000.0);
  r.get("cell_m", g.cell_m, 0.01, 10.0);
  r.finish();
}
}  // namespace

bool sends_features(Method m) {
  return m != Method::kNone && m != Method::kEarly && m != Method::kLate;
}

Method method_from_name(const std::string& name) {
  for (std::size_t i = 0; i < kModelMethodNames.size(); ++i)
    if (name == kModelMethodNames[i]) return static_cast<Method>(i);
  throw Error("method '" + name + "'", "unknown fusion method (" + known_model_methods() + ")");
}

const std::vector<std::string>& method_names() {
  static const std::vector<std::string> names(kModelMethodNames.begin(), kModelMethodNames.end());
  return names;
}

std::string method_name(Method m) {
  return std::string(kModelMethodNames.at(static_cast<std::size_t>(m)));
}

void CoreConfig::set_spatial_ratio(double ratio) {
  if (!(ratio > 0.0 && ratio <= 1.0))
    throw Error("spatial_ratio", "must be in (0, 1], got " + std::to_string(ratio));
  compression.top_k = compression.uniform = std::sqrt(ratio);
}

CoreConfig load_core_config(YamlReader& r) {
  CoreConfig c;
  std::string method = method_name(c.method);
  r.get("method", method);
  try {
    c.method = method_from_name(method);
  } catch (const Error& e) {
    r.fail("method", e.what());
  }
  r.get("threads", c.threads, 1, 256);
  r.get("seed", c.seed);
  {
    YamlReader b = r.child("bev");
    if (b.has("grid")) load_grid(b.child("grid"), c.bev.grid);
    b.get("z_min_m", c.bev.z_min_m, -20.0, 20.0);
    b.get("z_max_m", c.bev.z_max_m, -20.0, 20.0);
    b.get("height_bins", c.bev.height_bins, 1, 64);
    b.get("density_norm_count", c.bev.density_norm_count, 2.0, 1e6);
    b.finish();
  }
  {
    YamlReader n = r.child("network");
    n.get("encoder_strides", c.net.encoder_strides);
    n.get("feature_channels", c.net.feature_channels, 1, 1024);
    n.get("message_channels", c.net.message_channels, 1, 1024);
    n.get("compressor_stride", c.net.compressor_stride, 1, 2);
    n.get("collab_kernel", c.net.collab_kernel, 1, 15);
    n.get("det_head_layers", c.net.det_head_layers, 0, 8);
    n.get("seg_channels", c.net.seg_channels, 1, 1024);
    n.get("seg_layers", c.net.seg_layers, 0, 8);
    n.get("recon_channels", c.net.recon_channels, 1, 1024);
    n.get("v2v_rounds", c.net.v2v_rounds, 1, 8);
    n.finish();
  }
  {
    YamlReader m = r.child("compression");
    m.get("top_k", c.compression.top_k, 1e-6, 1.0);
    m.get("uniform", c.compression.uniform, 1e-6, 1.0);
    m.get("confidence_threshold", c.compression.confidence_threshold, 0.0, 1.0);
    std::string q = c.compression.quant == WireQuant::kFp16 ? "fp16" : "int8";
    m.get("quant", q);
    if (q != "fp16" && q != "int8") m.fail("quant", "expected fp16 or int8, got '" + q + "'");
    c.compression.quant = q == "fp16" ? WireQuant::kFp16 : WireQuant::kInt8;
    m.finish();
  }
  {
    YamlReader d = r.child("detection");
    auto& x = c.detection;
    if (d.has("anchor_sizes")) {  // [[length_m, width_m, height_m, z_m], ...]
      std::vector<std::vector<double>> sizes;
      d.get("anchor_sizes", sizes);
      if (sizes.empty() || sizes.size() > 8)
        throw Error(r.file() + ": detection.anchor_sizes", "needs 1 to 8 sizes");
      x.anchor_sizes.clear();
      for (const auto& s : sizes) {
        if (s.size() != 4)
          throw Error(r.file() + ": detection.anchor_sizes",
                      "each size is [length_m, width_m, height_m, z_m]");
        x.anchor_sizes.push_back({s[0], s[1], s[2], s[3]});
      }
    }
    d.get("pos_iou", x.pos_iou, 0.0, 1.0);
    d.get("neg_iou", x.neg_iou, 0.0, 1.0);
    d.get("focal_alpha", x.focal_alpha, 0.0, 1.0);
    d.get("focal_gamma", x.focal_gamma, 0.0, 10.0);
    d.get("smooth_l1_beta", x.smooth_l1_beta, 1e-6, 10.0);
    d.get("score_threshold", x.score_threshold, 0.0, 1.0);
    d.get("nms_iou", x.nms_iou, 0.0, 1.0);
    d.get("max_detections", x.max_detections, 1, 100000);
    d.finish();
  }
  {
    YamlReader t = r.child("train");
    auto& x = c.train;
    t.get("learning_rate", x.learning_rate, 1e-8, 1.0);
    t.get("weight_decay", x.weight_decay, 0.0, 1.0);
    t.get("warm_lr_scale", x.warm_lr_scale, 0.0, 1.0);
    t.get("warmup_steps", x.warmup_steps, 0, 100000000);
    t.get("min_lr_ratio", x.min_lr_ratio, 0.0, 1.0);
    t.get("recon_weight", x.recon_weight, 0.0, 1e3);
    t.get("epochs", x.epochs, 1, 100000);
    t.get("patience", x.patience, 1, 100000);
    t.get("seed", x.seed);
    t.get("out_dir", x.out_dir);
    t.get("resume_from", x.resume_from);
    t.get("init_from", x.init_from);
    t.get("progress", x.progress);
    t.get("augment", x.augment);
    t.get("aug_rotation_deg", x.aug_rotation_deg, 0.0, 180.0);
    t.get("aug_scale_min", x.aug_scale_min, 0.5, 2.0);
    t.get("aug_scale_max", x.aug_scale_max, 0.5, 2.0);
    t.get("distill_from", x.distill_from);
    t.get("distill_weight", x.distill_weight, 0.0, 1e6);
    t.get("distill_occupied_only", x.distill_occupied_only);
    t.finish();
  }
  r.finish();
  validate(c, r.file());
  return c;
}

CoreConfig load_core_config_file(const std::string& path) {
  YamlReader r = YamlReader::load_file(path);
  return load_core_config(r);
}

void validate(const CoreConfig& c, const std::string& where) {
  const BevGrid& g = c.bev.grid;
  need(g.x_max_m > g.x_min_m && g.y_max_m > g.y_min_m, where + ": bev.grid",
       "empty extent (max must exceed min)");
  const double cols = (g.x_max_m - g.x_min_m) / g.cell_m, rows = (g.y_max_m - g.y_min_m) / g.cell_m;
  need(std::abs(cols - std::round(cols)) < 1e-6 && std::abs(rows - std::round(rows)) < 1e-6,
       where + ": bev.grid", "extent is not a whole number of cells");
  need(c.bev.z_max_m > c.bev.z_min_m, where + ": bev.z_max_m", "must exceed z_min_m");
  need(!c.net.encoder_strides.empty(), where + ": network.encoder_strides", "needs >= 1 layer");
  for (int s : c.net.encoder_strides)
    need(s == 1 || s == 2, where + ": network.encoder_strides", "each stride must be 1 or 2");
  const int stride = c.net.feature_stride() * c.net.compressor_stride;
  need(g.rows() % stride == 0 && g.cols() % stride == 0, where + ": bev.grid",
       "rows and cols must be divisible by the encoder x compressor stride " +
           std::to_string(stride));
  need(c.net.feature_stride() <= 8, where + ": network.encoder_strides",
       "total stride above 8 cannot be undone by the 3-block reconstruction decoder");
  need(c.net.collab_kernel % 2 == 1, where + ": network.collab_kernel", "must be odd");
  need(c.detection.neg_iou <= c.detection.pos_iou, where + ": detection.neg_iou",
       "must not exceed pos_iou");
  need(!c.detection.anchor_sizes.empty() && c.detection.anchor_sizes.size() <= 8,
       where + ": detection.anchor_sizes", "needs 1 to 8 sizes");
  for (const AnchorSize& a : c.detection.anchor_sizes) {
    need(a.length_m >= 0.1 && a.length_m <= 30 && a.width_m >= 0.1 && a.width_m <= 30 &&
             a.height_m >= 0.1 && a.height_m <= 30,
         where + ": detection.anchor_sizes", "length, width and height must be in [0.1, 30] m");
    need(a.z_m >= -20 && a.z_m <= 20, where + ": detection.anchor_sizes",
         "z_m must be in [-20, 20] m");
  }
  const TrainConfig& t = c.train;
  need(t.aug_scale_min <= t.aug_scale_max, where + ": train.aug_scale_min",
       "must not exceed aug_scale_max");
  need(t.learning_rate > 0 && t.weight_decay >= 0 && t.warm_lr_scale >= 0 && t.warm_lr_scale <= 1 &&
           t.min_lr_ratio >= 0 && t.min_lr_ratio <= 1 && t.warmup_steps >= 0,
       where + ": train", "learning rate, decay, warm_lr_scale or min_lr_ratio out of range");
  need(t.resume_from.empty() || t.init_from.empty(), where + ": train.init_from",
       "cannot be combined with resume_from (the resumed run has its own warm start)");
  need(t.distill_from.empty() || c.method != Method::kEarly, where + ": train.distill_from",
       "the student is the early model itself: distil a fusion method (core, fcooper, ...)");
}

std::string shape_json(const CoreConfig& c) {
  nlohmann::json j;
  j["method"] = method_name(c.method);
  j["bev_rows"] = c.bev.grid.rows();
  j["bev_cols"] = c.bev.grid.cols();
  j["bev_channels"] = c.bev.channels();
  j["encoder_strides"] = c.net.encoder_strides;
  j["feature_channels"] = c.net.feature_channels;
  j["det_head_layers"] = c.net.det_head_layers;
  j["anchors_per_cell"] = c.detection.anchors_per_cell();
  j["seg_channels"] = c.net.seg_channels;
  j["seg_layers"] = c.net.seg_layers;
  // The shapes of the modules a method has, and only those: a none checkpoint fits
  // whatever message settings the config has.
  if (sends_features(c.method)) {
    j["message_channels"] = c.net.message_channels;
    j["compressor_stride"] = c.net.compressor_stride;
  }
  if (c.method == Method::kCore || c.method == Method::kCoreNoRecon)
    j["collab_kernel"] = c.net.collab_kernel;
  if (c.method == Method::kCore) j["recon_channels"] = c.net.recon_channels;
  return j.dump();
}

std::string config_json(const CoreConfig& c) {
  nlohmann::json j = nlohmann::json::parse(shape_json(c));
  // The whole network config, also the parts the method has no module for.
  j["message_channels"] = c.net.message_channels;
  j["compressor_stride"] = c.net.compressor_stride;
  j["collab_kernel"] = c.net.collab_kernel;
  j["recon_channels"] = c.net.recon_channels;
  const BevGrid& g = c.bev.grid;
  j["grid"] = {g.x_min_m, g.x_max_m, g.y_min_m, g.y_max_m, g.cell_m};
  j["z_range_m"] = {c.bev.z_min_m, c.bev.z_max_m};
  j["density_norm_count"] = c.bev.density_norm_count;
  j["top_k"] = c.compression.top_k;
  j["uniform"] = c.compression.uniform;
  if (c.method == Method::kWhere2comm)
    j["confidence_threshold"] = c.compression.confidence_threshold;
  if (c.method == Method::kV2VNet) j["v2v_rounds"] = c.net.v2v_rounds;
  j["quant"] = c.compression.quant == WireQuant::kFp16 ? "fp16" : "int8";
  const auto& d = c.detection;
  j["anchor_lwhz_m"] = nlohmann::json::array();
  for (const AnchorSize& a : d.anchor_sizes)
    j["anchor_lwhz_m"].push_back({a.length_m, a.width_m, a.height_m, a.z_m});
  j["iou_pos_neg"] = {d.pos_iou, d.neg_iou};
  j["score_threshold"] = d.score_threshold;
  j["nms_iou"] = d.nms_iou;
  j["learning_rate"] = c.train.learning_rate;
  j["recon_weight"] = c.train.recon_weight;
  j["weight_decay"] = c.train.weight_decay;
  j["warm_lr_scale"] = c.train.warm_lr_scale;
  j["schedule"] = {c.train.warmup_steps, c.train.min_lr_ratio};
  j["augment"] = c.train.augment;
  if (!c.train.distill_from.empty()) j["distill"] = {c.train.distill_from, c.train.distill_weight};
  j["seed"] = c.seed;
  return j.dump();
}

}  // namespace coopsim::core_model
