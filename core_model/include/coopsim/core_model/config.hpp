#pragma once
// The one typed config of core_model: every number of the network, the heads, the
// losses and the trainer, with its default and unit here and its limits in
// config.cpp (load_core_config). Defaults are the "lite" grid for a 2-core CPU; the
// paper grid is core_model/configs/paper_grid.yaml.
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/common/bev_grid.hpp"
#include "coopsim/common/seg_class.hpp"
#include "coopsim/common/yaml_config.hpp"

namespace coopsim::core_model {

// Fusion methods: one backbone and heads, one fusion module differs. The last four are
// the CORE paper's other baselines (fusion_baselines.hpp): OPV2V's attentive fusion,
// V2VNet's graph message passing, DiscoNet's distilled edge weights and Where2comm's
// confidence-selected cells.
enum class Method {
  kNone,
  kEarly,
  kLate,
  kFCooper,
  kCore,
  kCoreNoRecon,
  kAttFuse,
  kV2VNet,
  kDiscoNet,
  kWhere2comm
};
// True for the methods that send a sparse feature message (all but none, early, late).
bool sends_features(Method m);
Method method_from_name(const std::string& name);  // throws Error on unknown names
std::string method_name(Method m);
const std::vector<std::string>& method_names();  // the one table: none, early, late, ...

enum class WireQuant { kFp16, kInt8 };

struct BevConfig {
  BevGrid grid;           // x, y extent and cell size (m)
  double z_min_m = -3.0;  // relative to the lidar
  double z_max_m = 1.0;
  int height_bins = 10;              // occupancy channels; + 1 density channel
  double density_norm_count = 64.0;  // density = min(1, log(1+n)/log(this))
  int channels() const { return height_bins + 1; }
};

struct NetworkConfig {
  std::vector<int> encoder_strides = {2, 1, 1};  // 3x3 conv + BN + ReLU each
  int feature_channels = 32;                     // C
  int message_channels = 16;                     // C'
  // 1 or 2: message grid = features / this. 1 by default: with the same training the
  // 0.8 m message grid lifted core from AP@0.5 0.452 / AP@0.7 0.330 (1.6 m, the paper
  // code's stride 2) to 0.525 / 0.355 (weights/README.md); the paper's grid keeps 2.
  int compressor_stride = 1;
  int collab_kernel = 3;    // l of the depthwise DConv (odd)
  int det_head_layers = 1;  // 3x3 conv + BN + ReLU before cls/reg
  int seg_channels = 16;
  int seg_layers = 1;  // 3x3 convs after the upsampling deconv
  int recon_channels = 16;
  // v2vnet: rounds of message passing at the receiver (weights shared across rounds).
  int v2v_rounds = 2;
  int feature_stride() const {
    int s = 1;
    for (int v : encoder_strides) s *= v;
    return s;
  }
};

// Which cells and how many bytes a message sends. The ratio K x R applies to the valid
// cells (those with at least one of the sender's own lidar points): empty cells are
// never sent, so the fraction of the grid sent is K x R x (valid / all cells).
struct CompressionConfig {
  double top_k = 0.9;    // fraction of valid message cells kept by channel-summed |activation|
  double uniform = 0.9;  // fraction of those kept uniformly at random
  // int8 (per-channel scale) by default: 16 B a cell at C' = 16 instead of fp16's 32,
  // which puts the default message under the paper's 115.3 KB; fp16 stays selectable.
  WireQuant quant = WireQuant::kInt8;
  // where2comm only: a valid cell is sent when the sender's own detection confidence
  // there (max over anchors, Gaussian-smoothed 5 x 5, sigma 1 as in the Where2comm
  // code) is at least this; top_k / uniform do not apply. 0.01 is the paper code's.
  double confidence_threshold = 0.01;
  double ratio() const { return top_k * uniform; }  // of the valid cells
};

// One anchor size per vehicle class: the centre z is in the lidar frame (ground at
// -1.9 m, so z = h / 2 - 1.9).
struct AnchorSize {
  double length_m = 3.9, width_m = 1.6, height_m = 1.56, z_m = -1.12;
};

struct DetectionConfig {
  // Each size at yaw 0 and 90 deg: anchors_per_cell() = 2 x sizes. The default is
  // OPV2V's one car size, which the shipped weights were trained with. The scenarios'
  // trucks and buses (12 x 2.5 x 3.2-3.6 m) reach IoU ~0.21 with it, so they only learn
  // through the forced best match; core_model/configs/vehicle_classes.yaml adds a truck
  // size (cars/vans 4.5 x 1.8 x 1.5, trucks/buses 12 x 2.5 x 3.4). Weights trained with
  // it under the new trainer scored lower on the held-out seeds (weights/README.md), so
  // it is not the default until a training beats the shipped set.
  std::vector<AnchorSize> anchor_sizes = {{3.9, 1.6, 1.56, -1.12}};
  int anchors_per_cell() const { return 2 * static_cast<int>(anchor_sizes.size()); }
  double pos_iou = 0.6, neg_iou = 0.45;
  double focal_alpha = 0.25, focal_gamma = 2.0;
  double smooth_l1_beta = 1.0 / 9.0;
  double score_threshold = 0.25;
  double nms_iou = 0.15;
  int max_detections = 100;
};

// Segmentation: one softmax over {background, vehicle, road, lane} at the BEV grid.
constexpr int kSegClasses = 4;
// Cell label values of the classes (common/seg_class.hpp numbers them once).
constexpr std::uint8_t kSegBackground = seg_label(SegClass::kBackground);
constexpr std::uint8_t kSegVehicle = seg_label(SegClass::kVehicle);
constexpr std::uint8_t kSegRoad = seg_label(SegClass::kRoad);
constexpr std::uint8_t kSegLane = seg_label(SegClass::kLane);

struct TrainConfig {
  // AdamW, one sample per step; lr(step) = learning_rate x group scale x schedule, the
  // schedule a linear warm-up over warmup_steps then a cosine to min_lr_ratio over
  // epochs x samples per epoch.
  double learning_rate = 0.002;
  double weight_decay = 1e-4;  // decoupled (AdamW); not on BN weights and biases
  // Parameters copied by init_from (the warm encoder and heads) learn at this fraction
  // of learning_rate, so the new fusion modules adapt before they disturb them.
  double warm_lr_scale = 0.1;
  int warmup_steps = 300;
  double min_lr_ratio = 0.01;
  // lambda of L_REC. The paper's 1 made recon 1.4% of the shipped core's loss and 3.1%
  // of a warm-started epoch on intersection data (the holistic BEV is mostly empty, so
  // its MSE is ~0.03); 10 makes it 24% of that epoch (weights/README.md).
  double recon_weight = 10.0;
  int epochs = 20;
  int patience = 3;  // early stopping on validation loss
  std::uint64_t seed = 42;
  std::string out_dir = "train_out";  // loss.csv, loss.png, checkpoints
  std::string resume_from;            // checkpoint path or empty
  std::string init_from;              // warm start: another method's checkpoint, or empty
  bool progress = true;
  // Augmentation of training samples (never of validation): flip about x with
  // probability 0.5, rotation uniform in +-aug_rotation_deg, scale uniform in
  // [aug_scale_min, aug_scale_max], the same similarity for every agent of a sample.
  bool augment = true;
  double aug_rotation_deg = 45.0;
  double aug_scale_min = 0.95, aug_scale_max = 1.05;
  // Distillation (DiscoNet): an `early` checkpoint whose encoder features on the
  // holistic cloud the student's fused features regress (MSE x distill_weight); with
  // distill_occupied_only, the mean is over the cells with a holistic point only.
  std::string distill_from;
  double distill_weight = 1.0;
  bool distill_occupied_only = false;
};

struct CoreConfig {
  Method method = Method::kCore;
  int threads = 1;  // at::set_num_threads
  std::uint64_t seed = 42;
  BevConfig bev;
  NetworkConfig net;
  CompressionConfig compression;
  DetectionConfig detection;
  TrainConfig train;

  bool uses_recon() const { return method == Method::kCore; }
  // Sets K = R = sqrt(ratio) so that the sent fraction is `ratio` (sweep 1.0 ... 0.1).
  void set_spatial_ratio(double ratio);
};

// Loads `reader` (keys as in configs/paper_grid.yaml); validates all limits.
CoreConfig load_core_config(YamlReader& reader);
CoreConfig load_core_config_file(const std::string& path);
void validate(const CoreConfig& c, const std::string& where);

// JSON of the fields that shape the network's parameters (checkpoint compatibility)
// and of the whole config (for the record).
std::string shape_json(const CoreConfig& c);
std::string config_json(const CoreConfig& c);

}  // namespace coopsim::core_model
