#include "eval_scores.hpp"

#include "coopsim/common/error.hpp"
#include "coopsim/dataset/layout.hpp"
#include "eval_json.hpp"

namespace coopsim::server {

namespace {

nlohmann::json ci_json(const Interval& i) {
  if (!i.defined) return nullptr;
  return nlohmann::json::array({i.lo, i.hi});
}

// "0.5" -> "ap50": the flat keys of eval.json and weights/eval.json.
std::string ap_key(double t) {
  return "ap" + std::to_string(static_cast<int>(std::lround(t * 100)));
}

}  // namespace

nlohmann::json EvalScores::add(const WorkItem& w, std::size_t index, const EvalFrame& f,
                               const MethodOutput& out, std::size_t in_range,
                               const std::string& method) {
  const std::string where =
      "eval " + method + " " + w.scenario + "/" + dataset::frame_stem(w.frame);
  AreaMatch match;
  FrameCounts counts;
  std::array<SegPixels, kNumSegClasses> pixels{};
  const bool has_seg = out.has_masks && f.has_gt_masks;
  try {
    match = match_in_area(out.boxes, f.gt, cfg.area, cfg.thresholds);
    counts = det.add_match(match);
    if (has_seg) {
      const Image* pred[kNumSegClasses] = {nullptr, nullptr, nullptr};
      const Image* gt[kNumSegClasses] = {nullptr, nullptr, nullptr};
      for (std::size_t c = 0; c < kNumSegClasses; ++c) {
        const SegClass cls = kScoredSegClasses[c];
        pred[c] = cls == SegClass::kVehicle ? &out.masks.vehicle
                  : cls == SegClass::kRoad  ? &out.masks.road
                                            : &out.masks.lane;
        gt[c] = cls == SegClass::kVehicle ? &f.gt_masks.vehicle
                : cls == SegClass::kRoad  ? &f.gt_masks.road
                                          : &f.gt_masks.lane;
        seg.add(cls, *pred[c], *gt[c]);
        // The frame's own pixels, for the bootstrap's resampled IoU.
        SegIouAccumulator one;
        one.add(cls, *pred[c], *gt[c]);
        const SegIouResult r = one.result(cls);
        pixels[c] = {r.intersection_px, r.union_px};
      }
    }
  } catch (const Error& e) {
    throw Error(where, e.what());
  }
  // The same frames split by partners in range: "0" (alone), "1+" (something to fuse).
  const std::string bucket = in_range == 0 ? "0" : "1+";
  det_by_partners.try_emplace(bucket, cfg.area, cfg.thresholds).first->second.add_match(match);
  ++frames_by_partners[bucket];
  const std::string& root = cfg.data_dirs[w.root];
  boot.add_frame({root, w.scenario, w.frame}, bucket, std::move(match), has_seg, pixels);
  std::uint64_t frame_bytes = 0;
  for (const auto& m : out.messages) {
    bytes.add_message(m.link, static_cast<std::int64_t>(index), m.bytes);
    frame_bytes += m.bytes;
  }
  nlohmann::json line{{"root", root},
                      {"scenario", w.scenario},
                      {"frame", w.frame},
                      {"ego", w.ego},
                      {"partners", w.others.size()},
                      {"partners_in_range", in_range},
                      {"predictions", counts.predictions},
                      {"gt_visible", counts.gt_visible},
                      {"gt_invisible", counts.gt_invisible},
                      {"messages", out.messages.size()},
                      {"bytes", frame_bytes}};
  if (cfg.operating_score) {
    std::size_t n = 0;
    for (const auto& b : out.boxes) n += b.score >= *cfg.operating_score;
    line["predictions_at_operating_score"] = n;  // before the area filter
  }
  for (std::size_t t = 0; t < cfg.thresholds.size(); ++t) {
    const std::string k = threshold_key(cfg.thresholds[t]);
    line["tp"][k] = counts.tp[t];
    line["fp"][k] = counts.fp[t];
    line["ignored"][k] = counts.ignored[t];
  }
  return line;
}

nlohmann::json EvalScores::to_json_summary(const EvalMethod& method, std::size_t frames,
                                           EvalSummary& summary, nlohmann::json& curves) const {
  if (cfg.bootstrap_replicates > 0)
    summary.ci = boot.run(cfg.bootstrap_replicates, cfg.bootstrap_seed, cfg.sorting);
  nlohmann::json j;
  j["method"] = method.name();
  j["method_settings"] = nlohmann::json::parse(method.settings_json());
  j["data"] = cfg.data_dirs;
  j["split"] = cfg.split;
  j["frames"] = frames;
  summary.time_steps = boot.time_steps();
  j["time_steps"] = summary.time_steps;
  j["ego_rule"] = cfg.egos == EgoRule::kAll ? "every CAV in turn"
                                            : "first CAV (numeric order) of each scenario";
  for (const auto& [bucket, acc] : det_by_partners) {
    const std::size_t n = frames_by_partners.at(bucket);
    nlohmann::json b{{"frames", n}};
    EvalSummary::Bucket& sb = summary.by_partners[bucket];
    sb.frames = n;
    for (std::size_t t = 0; t < cfg.thresholds.size(); ++t) {
      sb.ap.push_back(acc.ap(cfg.thresholds[t], cfg.sorting));
      nlohmann::json a = to_json(sb.ap.back());
      if (summary.ci) a["ci95"] = ci_json(summary.ci->bucket.at(bucket)[t]);
      b["ap"][threshold_key(cfg.thresholds[t])] = a;
      b[ap_key(cfg.thresholds[t])] = a["value"];
      if (summary.ci) b[ap_key(cfg.thresholds[t]) + "_ci"] = a["ci95"];
    }
    j["ap_by_partners"][bucket] = b;
  }
  j["eval_area"] = to_json(cfg.area);
  j["ap_sorting"] = cfg.sorting == ApSorting::kGlobal ? "global" : "per_frame";
  for (std::size_t t = 0; t < cfg.thresholds.size(); ++t) {
    const std::string k = threshold_key(cfg.thresholds[t]);
    const ApResult global = det.ap(cfg.thresholds[t], ApSorting::kGlobal),
                   per_frame = det.ap(cfg.thresholds[t], ApSorting::kPerFrame);
    const ApResult& chosen = cfg.sorting == ApSorting::kGlobal ? global : per_frame;
    summary.ap.push_back(chosen);
    j["ap"][k] = to_json(chosen);
    if (summary.ci) j["ap"][k]["ci95"] = ci_json(summary.ci->ap[t]);
    j[ap_key(cfg.thresholds[t])] = j["ap"][k]["value"];
    if (summary.ci) j[ap_key(cfg.thresholds[t]) + "_ci"] = j["ap"][k]["ci95"];
    j["ap_global"][k] = to_json(global);
    j["ap_per_frame"][k] = to_json(per_frame);
    if (cfg.operating_score) {
      summary.operating.push_back(det.at_score(cfg.thresholds[t], *cfg.operating_score));
      const auto& op = summary.operating.back();
      j["operating_point"][k] = {
          {"precision", op.defined ? nlohmann::json(op.precision) : nlohmann::json(nullptr)},
          {"recall", op.defined ? nlohmann::json(op.recall) : nlohmann::json(nullptr)},
          {"tp", op.tp},
          {"fp", op.fp},
          {"num_gt", op.num_gt}};
    }
    nlohmann::json c = nlohmann::json::array();
    for (const auto& p : global.curve) c.push_back({p.recall, p.precision, p.score});
    curves[k] = {{"columns", {"recall", "precision", "score"}}, {"points", c}};
  }
  if (cfg.operating_score) j["operating_score"] = *cfg.operating_score;
  for (std::size_t c = 0; c < kNumSegClasses; ++c) {
    const SegClass cls = kScoredSegClasses[c];
    summary.seg[c] = seg.result(cls);
    j["seg_iou"][seg_class_name(cls)] = to_json(summary.seg[c]);
    if (summary.ci) j["seg_iou"][seg_class_name(cls)]["ci95"] = ci_json(summary.ci->seg[c]);
  }
  if (summary.ci) {
    j["bootstrap"] = {{"replicates", summary.ci->replicates},
                      {"seed", summary.ci->seed},
                      {"unit", "time step (root, scenario, frame); its ego-frames together"},
                      {"time_steps", summary.ci->time_steps},
                      {"interval", "percentile 2.5-97.5"}};
  } else {
    j["bootstrap"] = nullptr;
  }
  const PartnerPerturbation& p = cfg.perturbation;
  j["perturbation"] = {{"pose_noise_m", p.pose_noise_m},
                       {"pose_noise_deg", p.pose_noise_deg},
                       {"noise_seed", p.noise_seed},
                       {"latency_steps", p.latency_steps},
                       {"skip_first_steps", p.skip_first_steps},
                       {"frames_skipped_latency", summary.frames_skipped_latency},
                       {"partners_unheard_latency", summary.partners_unheard_latency}};
  if (bytes.messages() > 0) {
    summary.bytes_per_message = bytes.per_message();
    j["bytes_per_message"] = to_json(bytes.per_message());
    j["bytes_per_frame"] = to_json(bytes.per_frame());
    for (const auto& [link, s] : bytes.per_link()) j["bytes_per_link"][link] = to_json(s);
  } else {
    j["bytes_per_message"] = nullptr;
    j["bytes_reason"] = "method sent no messages";
  }
  return j;
}

}  // namespace coopsim::server
