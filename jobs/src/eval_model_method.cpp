#include "coopsim/jobs/eval_model_method.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <utility>

#include "coopsim/agent/agent_wire.hpp"
#include "coopsim/comm/validation.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/core_model/dataset_source.hpp"
#include "coopsim/core_model/model.hpp"

namespace coopsim::jobs {

namespace cm = coopsim::core_model;

namespace {

// A binary class mask of the model ([row][col], 0/1) as a 0/255 PNG-orientation Image.
Image to_png_mask(const cm::Perception& p, SegClass c) {
  const int rows = p.mask_grid.rows(), cols = p.mask_grid.cols();
  Image img(cols, rows, 1, 0);
  const std::vector<std::uint8_t> m = p.mask(c);
  for (int r = 0; r < rows; ++r)
    for (int col = 0; col < cols; ++col)
      if (m[static_cast<std::size_t>(r) * cols + col]) *img.at(col, rows - 1 - r) = 255;
  return img;
}

std::string cav_name(std::int64_t id) {
  return "cav_" + std::to_string(id);
}

std::string link_name(std::int64_t from, std::int64_t to) {
  return cav_name(from) + "->" + cav_name(to);
}

}  // namespace

std::optional<BevBox> own_footprint(const server::EvalFrame& f) {
  for (const auto& r : f.others) {
    for (const auto& o : r.objects) {
      if (o.id != f.ego.cav_id) continue;
      dataset::ObjectRecord now = o;
      now.box.pose = f.ego.ego_pose;  // the size from the listing, the pose the ego's own
      return dataset::to_ego_box(now, f.ego.lidar_pose);
    }
  }
  return std::nullopt;
}

ModelEvalMethod::ModelEvalMethod(const ModelMethodConfig& config) : config_(config) {
  if (config.weights.empty()) throw UsageError("eval --weights", "model methods need --weights");
  if (!(config.ap_score_floor >= 0.0 &&
        config.ap_score_floor <= config.model.detection.score_threshold))
    throw UsageError("eval --ap-score-floor",
                     "must be in [0, detection.score_threshold = " +
                         std::to_string(config.model.detection.score_threshold) + "]");
  // The decoding copy: everything as configured but the score threshold (see header).
  cm::CoreConfig decoding = config.model;
  decoding.detection.score_threshold = config.ap_score_floor;
  model_ = std::make_unique<cm::CoreModel>(decoding);
  model_->load(config.weights);
}

ModelEvalMethod::~ModelEvalMethod() = default;

std::string ModelEvalMethod::name() const {
  return cm::method_name(config_.model.method);
}

std::string ModelEvalMethod::settings_json() const {
  nlohmann::json j;
  j["weights"] = config_.weights;
  j["ratio"] = config_.model.compression.ratio();
  if (config_.model.method == cm::Method::kWhere2comm)
    j["confidence_threshold"] = config_.model.compression.confidence_threshold;
  j["wire_values"] = config_.model.compression.quant == cm::WireQuant::kFp16 ? "fp16" : "int8";
  j["comm_range_m"] = config_.comm_range_m;
  j["max_partners"] = config_.max_partners;
  j["operating_score_threshold"] = config_.model.detection.score_threshold;
  j["ap_score_floor"] = config_.ap_score_floor;
  j["drop_own_boxes"] = config_.drop_own_boxes;
  j["own_boxes_dropped"] = own_boxes_dropped_;
  j["config"] = nlohmann::json::parse(cm::config_json(config_.model));
  return j.dump();
}

server::MethodOutput ModelEvalMethod::infer(const server::EvalFrame& f) {
  const Pose& ego_pose = f.ego.lidar_pose;
  std::vector<Pose> poses;
  for (const auto& r : f.others) poses.push_back(r.lidar_pose);
  std::vector<const dataset::FrameRecord*> partners;
  for (const std::size_t k :
       select_partners(ego_pose, poses, config_.comm_range_m, config_.max_partners))
    partners.push_back(&f.others[k]);

  server::MethodOutput out;
  const auto step = static_cast<std::uint64_t>(f.frame);
  const auto ego_id = static_cast<std::uint32_t>(f.ego.cav_id);
  cm::Perception p;
  switch (config_.model.method) {
    case cm::Method::kNone:
      p = model_->fuse(model_->encode(f.ego.cloud, ego_pose, ego_id, step), {}, &f.mask_grid);
      break;
    case cm::Method::kEarly: {
      std::vector<cm::PosedCloud> clouds;
      for (const auto* r : partners) {
        clouds.push_back({&r->cloud, r->lidar_pose});
        const comm::PointsMsg sent = agent::to_points_msg(
            r->cloud, r->lidar_pose, cav_name(r->cav_id), static_cast<std::int64_t>(step));
        out.messages.push_back({link_name(r->cav_id, f.ego.cav_id), comm::wire_bytes(sent)});
      }
      p = model_->fuse(model_->encode_early(f.ego.cloud, ego_pose, clouds), {}, &f.mask_grid);
      break;
    }
    case cm::Method::kLate: {
      p = model_->fuse(model_->encode(f.ego.cloud, ego_pose, ego_id, step), {}, &f.mask_grid);
      std::vector<std::pair<Pose, std::vector<BevBox>>> boxes;
      for (const auto* r : partners) {
        const cm::Encoded e =
            model_->encode(r->cloud, r->lidar_pose, static_cast<std::uint32_t>(r->cav_id), step);
        // On the wire: the partner's boxes at its operating threshold only.
        std::vector<BevBox> sent_boxes;
        for (const BevBox& b : model_->fuse(e, {}).boxes)
          if (b.score >= config_.model.detection.score_threshold) sent_boxes.push_back(b);
        boxes.push_back({r->lidar_pose, std::move(sent_boxes)});
        const comm::BoxesMsg sent =
            agent::to_boxes_msg(boxes.back().second, r->lidar_pose, cav_name(r->cav_id),
                                static_cast<std::int64_t>(step));
        out.messages.push_back({link_name(r->cav_id, f.ego.cav_id), comm::wire_bytes(sent)});
      }
      p.boxes = cm::late_fuse(ego_pose, p.boxes, boxes, config_.model.detection);
      break;
    }
    default: {  // intermediate fusion: encode every partner, send its sparse message
      std::vector<cm::SparseMessage> msgs;
      for (const auto* r : partners) {
        cm::Encoded e =
            model_->encode(r->cloud, r->lidar_pose, static_cast<std::uint32_t>(r->cav_id), step);
        const comm::FeatureMsg sent = agent::to_feature_msg(e.message, cav_name(r->cav_id));
        out.messages.push_back({link_name(r->cav_id, f.ego.cav_id), comm::wire_bytes(sent)});
        msgs.push_back(std::move(e.message));
      }
      p = model_->fuse(model_->encode(f.ego.cloud, ego_pose, ego_id, step), msgs, &f.mask_grid);
      break;
    }
  }
  if (config_.drop_own_boxes) {
    if (const auto own = own_footprint(f))
      own_boxes_dropped_ +=
          core_model::drop_boxes_on_own_body(p.boxes, *own, config_.model.detection.nms_iou);
  }
  out.boxes = std::move(p.boxes);
  out.has_masks = true;
  out.masks.vehicle = to_png_mask(p, SegClass::kVehicle);
  out.masks.road = to_png_mask(p, SegClass::kRoad);
  out.masks.lane = to_png_mask(p, SegClass::kLane);
  return out;
}

}  // namespace coopsim::jobs
