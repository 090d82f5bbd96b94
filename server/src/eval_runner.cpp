#include "coopsim/server/eval_runner.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "coopsim/common/error.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/common/partners.hpp"
#include "coopsim/common/progress.hpp"
#include "coopsim/dataset/dataset_reader.hpp"
#include "coopsim/dataset/layout.hpp"
#include "eval_json.hpp"
#include "eval_png.hpp"

namespace coopsim::server {

namespace fs = std::filesystem;

namespace {

struct WorkItem {
  std::string scenario;
  std::int64_t ego = 0;
  std::vector<std::int64_t> others;
  int frame = 0;
};

bool has_masks(const std::string& root, const std::string& split, const std::string& scenario,
               std::int64_t cav, int frame) {
  std::error_code ec;
  for (const char* s : {"_road.png", "_lane.png", "_vehicle.png"}) {
    if (!fs::is_regular_file(dataset::frame_file(root, split, scenario, cav, frame, s), ec))
      return false;
  }
  return true;
}

// Indices into f.others of the CAVs in the ego's scene: the partner rule the models
// fuse with (common/partners.hpp).
std::vector<std::size_t> scene_partners(const EvalFrame& f, double range_m, int max_partners) {
  std::vector<Pose> poses;
  for (const auto& o : f.others) poses.push_back(o.lidar_pose);
  return select_partners(f.ego.lidar_pose, poses, range_m, max_partners);
}

// The GT union of the ego's record and its scene partners' records, in the ego's lidar
// frame. A vehicle seen only by a CAV out of range stays as the ego lists it (usually
// invisible, so ignored): no method can know of it (OpenCOOD drops CAVs beyond the
// communication range from the ego's scene in the same way).
std::vector<GtBox> union_gt(const EvalFrame& f, const EvalArea& area,
                            const std::vector<std::size_t>& partners) {
  std::map<std::int64_t, GtBox> by_id;
  auto add = [&](const dataset::FrameRecord& r) {
    for (const auto& o : r.objects) {
      if (o.id == f.ego.cav_id) continue;
      auto it = by_id.find(o.id);
      if (it == by_id.end()) {
        by_id[o.id] = {dataset::to_ego_box(o, f.ego.lidar_pose), o.visible()};
      } else {
        it->second.visible = it->second.visible || o.visible();
      }
    }
  };
  add(f.ego);
  for (const std::size_t k : partners) add(f.others[k]);
  std::vector<GtBox> out;
  for (const auto& [id, g] : by_id) {
    if (area.contains(g.box.x_m, g.box.y_m)) out.push_back(g);
  }
  return out;
}

void write_text_atomic(const std::string& path, const std::string& text) {
  {
    std::ofstream out(path + ".tmp", std::ios::trunc);
    if (!out) throw Error(path, "cannot open for writing");
    out << text;
    if (!out) throw Error(path, "write failed");
  }
  std::error_code ec;
  fs::rename(path + ".tmp", path, ec);
  if (ec) throw Error(path, "cannot rename into place: " + ec.message());
}

// Stage 1: the ego-frames to score, in order (every CAV as ego, or the first), each
// with the other CAVs whose frame is complete; strided down to max_frames.
std::vector<WorkItem> plan_work(const EvalConfig& cfg, const dataset::DatasetReader& reader,
                                std::map<std::string, BevGrid>& grids) {
  std::vector<WorkItem> work;
  for (const auto& scenario : reader.scenarios(cfg.split)) {
    const auto cavs = reader.cavs(cfg.split, scenario);
    if (cavs.empty()) continue;
    grids[scenario] = reader.protocol(cfg.split, scenario).mask_grid;
    const std::size_t n_egos = cfg.egos == EgoRule::kAll ? cavs.size() : 1;
    for (std::size_t e = 0; e < n_egos; ++e) {
      for (const int frame : reader.frames(cfg.split, scenario, cavs[e])) {
        WorkItem w{scenario, cavs[e], {}, frame};
        for (std::size_t k = 0; k < cavs.size(); ++k) {
          if (k != e &&
              dataset::is_frame_complete(cfg.data_dir, cfg.split, scenario, cavs[k], frame))
            w.others.push_back(cavs[k]);
        }
        work.push_back(w);
      }
    }
  }
  if (cfg.max_frames > 0 && work.size() > cfg.max_frames) {
    std::vector<WorkItem> strided;
    for (std::size_t k = 0; k < cfg.max_frames; ++k)
      strided.push_back(work[k * work.size() / cfg.max_frames]);
    work = std::move(strided);
  }
  return work;
}

// Stage 2: one ego-frame read: the ego's and the others' records, the scene partners,
// the scene's GT union and the GT masks (checked against the protocol's grid).
EvalFrame load_eval_frame(const EvalConfig& cfg, const dataset::DatasetReader& reader,
                          const WorkItem& w, const BevGrid& mask_grid, bool clouds,
                          std::vector<std::size_t>& partners) {
  EvalFrame f;
  f.split = cfg.split;
  f.scenario = w.scenario;
  f.frame = w.frame;
  f.area = cfg.area;
  f.mask_grid = mask_grid;
  f.ego = reader.load_frame(cfg.split, w.scenario, w.ego, w.frame, clouds);
  for (const auto cav : w.others)
    f.others.push_back(reader.load_frame(cfg.split, w.scenario, cav, w.frame, clouds));
  partners = scene_partners(f, cfg.partner_range_m, cfg.max_partners);
  f.gt = union_gt(f, cfg.area, partners);
  f.has_gt_masks = has_masks(cfg.data_dir, cfg.split, w.scenario, w.ego, w.frame);
  if (!f.has_gt_masks) return f;
  f.gt_masks = reader.load_masks(cfg.split, w.scenario, w.ego, w.frame);
  for (const Image* m : {&f.gt_masks.road, &f.gt_masks.lane, &f.gt_masks.vehicle}) {
    if (m->width != f.mask_grid.cols() || m->height != f.mask_grid.rows()) {
      throw Error(
          dataset::frame_file(cfg.data_dir, cfg.split, w.scenario, w.ego, w.frame, "_*.png"),
          "mask is " + std::to_string(m->width) + "x" + std::to_string(m->height) +
              " but data_protocol.yaml's mask_grid is " + std::to_string(f.mask_grid.cols()) + "x" +
              std::to_string(f.mask_grid.rows()));
    }
  }
  return f;
}

// Stage 3: everything scored over the frames (detection overall and by partners in
// range, segmentation, bytes), fed one method output at a time.
struct EvalScores {
  EvalScores(const EvalConfig& cfg) : cfg(cfg), det(cfg.area, cfg.thresholds) {}

  // Scores one frame; returns its frames.jsonl line.
  nlohmann::json add(const WorkItem& w, std::size_t index, const EvalFrame& f,
                     const MethodOutput& out, std::size_t in_range, const std::string& method) {
    const std::string where =
        "eval " + method + " " + w.scenario + "/" + dataset::frame_stem(w.frame);
    FrameCounts counts;
    try {
      counts = det.add_frame(out.boxes, f.gt);
      if (out.has_masks && f.has_gt_masks) {
        seg.add(SegClass::kVehicle, out.masks.vehicle, f.gt_masks.vehicle);
        seg.add(SegClass::kRoad, out.masks.road, f.gt_masks.road);
        seg.add(SegClass::kLane, out.masks.lane, f.gt_masks.lane);
      }
    } catch (const Error& e) {
      throw Error(where, e.what());
    }
    // The same frames split by partners in range: "0" (alone), "1+" (something to fuse).
    const std::string bucket = in_range == 0 ? "0" : "1+";
    det_by_partners.try_emplace(bucket, cfg.area, cfg.thresholds)
        .first->second.add_frame(out.boxes, f.gt);
    ++frames_by_partners[bucket];
    std::uint64_t frame_bytes = 0;
    for (const auto& m : out.messages) {
      bytes.add_message(m.link, static_cast<std::int64_t>(index), m.bytes);
      frame_bytes += m.bytes;
    }
    nlohmann::json line{{"scenario", w.scenario},
                        {"frame", w.frame},
                        {"ego", w.ego},
                        {"partners", w.others.size()},
                        {"partners_in_range", in_range},
                        {"predictions", counts.predictions},
                        {"gt_visible", counts.gt_visible},
                        {"gt_invisible", counts.gt_invisible},
                        {"messages", out.messages.size()},
                        {"bytes", frame_bytes}};
    for (std::size_t t = 0; t < cfg.thresholds.size(); ++t) {
      const std::string k = threshold_key(cfg.thresholds[t]);
      line["tp"][k] = counts.tp[t];
      line["fp"][k] = counts.fp[t];
      line["ignored"][k] = counts.ignored[t];
    }
    return line;
  }

  // Stage 4: eval.json's content (and the PR curves into `curves`), filling `summary`.
  nlohmann::json to_json_summary(const EvalMethod& method, std::size_t frames, EvalSummary& summary,
                                 nlohmann::json& curves) const;

  const EvalConfig& cfg;
  DetectionAccumulator det;
  std::map<std::string, DetectionAccumulator> det_by_partners;
  std::map<std::string, std::size_t> frames_by_partners;
  SegIouAccumulator seg;
  ByteStats bytes;
};

nlohmann::json EvalScores::to_json_summary(const EvalMethod& method, std::size_t frames,
                                           EvalSummary& summary, nlohmann::json& curves) const {
  nlohmann::json j;
  j["method"] = method.name();
  j["method_settings"] = nlohmann::json::parse(method.settings_json());
  j["data"] = cfg.data_dir;
  j["split"] = cfg.split;
  j["frames"] = frames;
  j["ego_rule"] = cfg.egos == EgoRule::kAll ? "every CAV in turn"
                                            : "first CAV (numeric order) of each scenario";
  for (const auto& [bucket, acc] : det_by_partners) {
    const std::size_t n = frames_by_partners.at(bucket);
    nlohmann::json b{{"frames", n}};
    EvalSummary::Bucket& sb = summary.by_partners[bucket];
    sb.frames = n;
    for (const double t : cfg.thresholds) {
      sb.ap.push_back(acc.ap(t, cfg.sorting));
      b["ap"][threshold_key(t)] = to_json(sb.ap.back());
    }
    j["ap_by_partners"][bucket] = b;
  }
  j["eval_area"] = to_json(cfg.area);
  j["ap_sorting"] = cfg.sorting == ApSorting::kGlobal ? "global" : "per_frame";
  for (const double t : cfg.thresholds) {
    const std::string k = threshold_key(t);
    const ApResult global = det.ap(t, ApSorting::kGlobal),
                   per_frame = det.ap(t, ApSorting::kPerFrame);
    const ApResult& chosen = cfg.sorting == ApSorting::kGlobal ? global : per_frame;
    summary.ap.push_back(chosen);
    j["ap"][k] = to_json(chosen);
    j["ap_global"][k] = to_json(global);
    j["ap_per_frame"][k] = to_json(per_frame);
    nlohmann::json c = nlohmann::json::array();
    for (const auto& p : global.curve) c.push_back({p.recall, p.precision, p.score});
    curves[k] = {{"columns", {"recall", "precision", "score"}}, {"points", c}};
  }
  for (std::size_t c = 0; c < kNumSegClasses; ++c) {
    const SegClass cls = kScoredSegClasses[c];
    summary.seg[c] = seg.result(cls);
    j["seg_iou"][seg_class_name(cls)] = to_json(summary.seg[c]);
  }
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

}  // namespace

EvalSummary run_eval(const EvalConfig& cfg, EvalMethod& method) {
  if (cfg.png_frames < 0) throw Error("eval", "png_frames < 0");
  const dataset::DatasetReader reader(cfg.data_dir);
  const fs::path split_dir = fs::path(cfg.data_dir) / cfg.split;
  if (!fs::is_directory(split_dir))
    throw Error(split_dir.string(), "split not found in the dataset");
  create_output_dir(cfg.out_dir);

  std::map<std::string, BevGrid> grids;
  const std::vector<WorkItem> work = plan_work(cfg, reader, grids);
  if (work.empty()) throw Error(split_dir.string(), "no complete frames to evaluate");

  EvalScores scores(cfg);
  EvalSummary summary;
  const std::string frames_path = (fs::path(cfg.out_dir) / "frames.jsonl").string();
  std::ofstream frames_out(frames_path, std::ios::trunc);
  if (!frames_out) throw Error(frames_path, "cannot open for writing");
  ProgressLine progress("eval " + method.name(), work.size(), "frames");
  for (std::size_t i = 0; i < work.size(); ++i) {
    const WorkItem& w = work[i];
    std::vector<std::size_t> partners;
    const EvalFrame f =
        load_eval_frame(cfg, reader, w, grids[w.scenario], method.needs_clouds(), partners);
    const MethodOutput out = method.infer(f);
    const nlohmann::json line = scores.add(w, i, f, out, partners.size(), method.name());
    frames_out << line.dump() << "\n" << std::flush;  // results as they come
    if (static_cast<int>(i) < cfg.png_frames) {
      const std::string png = (fs::path(cfg.out_dir) /
                               ("bev_" + w.scenario + "_" + dataset::frame_stem(w.frame) + ".png"))
                                  .string();
      write_eval_png(png, f, out);
      summary.png_paths.push_back(png);
    }
    progress.update(i + 1);
  }
  progress.finish();

  nlohmann::json curves;
  nlohmann::json j = scores.to_json_summary(method, work.size(), summary, curves);
  nlohmann::json pngs = nlohmann::json::array();
  for (const auto& p : summary.png_paths) pngs.push_back(fs::path(p).filename().string());
  j["pngs"] = pngs;
  j["frames_file"] = "frames.jsonl";

  summary.frames = work.size();
  summary.eval_json_path = (fs::path(cfg.out_dir) / "eval.json").string();
  write_text_atomic((fs::path(cfg.out_dir) / "pr_curves.json").string(), curves.dump() + "\n");
  write_text_atomic(summary.eval_json_path, j.dump(2) + "\n");
  spdlog::info("eval: {} frames of {} scored with {} -> {}", work.size(), cfg.split, method.name(),
               summary.eval_json_path);
  return summary;
}

}  // namespace coopsim::server
