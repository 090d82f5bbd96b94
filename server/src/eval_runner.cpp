#include "coopsim/server/eval_runner.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "coopsim/common/atomic_file.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/common/partners.hpp"
#include "coopsim/common/progress.hpp"
#include "coopsim/dataset/dataset_reader.hpp"
#include "coopsim/dataset/layout.hpp"
#include "coopsim/dataset/scene_ground_truth.hpp"
#include "eval_partner_input.hpp"
#include "eval_png.hpp"
#include "eval_scores.hpp"

namespace coopsim::server {

namespace fs = std::filesystem;

namespace {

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

// The scene's GT (dataset/scene_ground_truth.hpp, the rule training uses): vehicles the
// ego's or a used partner's lidar hit are visible targets; inside the evaluation area.
std::vector<GtBox> union_gt(const EvalFrame& f, const EvalArea& area,
                            const std::vector<std::size_t>& partners) {
  std::vector<const dataset::FrameRecord*> used;
  for (const std::size_t k : partners) used.push_back(&f.others[k]);
  std::vector<GtBox> out;
  for (const dataset::SceneTarget& t : dataset::scene_ground_truth(f.ego, used)) {
    if (area.contains(t.box.x_m, t.box.y_m)) out.push_back(GtBox{t.box, t.visible});
  }
  return out;
}

// One dataset root as the runner reads it.
struct Root {
  std::string dir;
  dataset::DatasetReader reader;
  std::map<std::string, BevGrid> grids;           // per scenario
  std::map<std::string, std::set<int>> recorded;  // per scenario: every CAV's frames
};

// Stage 1: the ego-frames to score, root after root, in order (every CAV as ego, or
// the first), each with the other CAVs whose frame is complete; frames whose delayed
// time step precedes the recording are skipped (latency); strided down to max_frames.
std::vector<WorkItem> plan_work(const EvalConfig& cfg, std::vector<Root>& roots,
                                std::size_t& skipped_latency) {
  std::vector<WorkItem> work;
  for (std::size_t ri = 0; ri < roots.size(); ++ri) {
    Root& root = roots[ri];
    for (const auto& scenario : root.reader.scenarios(cfg.split)) {
      const auto cavs = root.reader.cavs(cfg.split, scenario);
      if (cavs.empty()) continue;
      root.grids[scenario] = root.reader.protocol(cfg.split, scenario).mask_grid;
      std::set<int>& recorded = root.recorded[scenario];
      for (const auto cav : cavs)
        for (const int frame : root.reader.frames(cfg.split, scenario, cav)) recorded.insert(frame);
      const std::size_t n_egos = cfg.egos == EgoRule::kAll ? cavs.size() : 1;
      for (std::size_t e = 0; e < n_egos; ++e) {
        for (const int frame : root.reader.frames(cfg.split, scenario, cavs[e])) {
          const int skip =
              std::max(cfg.perturbation.latency_steps, cfg.perturbation.skip_first_steps);
          if (frame - skip < *recorded.begin()) {
            ++skipped_latency;  // nothing could have been heard K steps earlier
            continue;
          }
          WorkItem w{ri, scenario, cavs[e], {}, frame};
          for (std::size_t k = 0; k < cavs.size(); ++k) {
            if (k != e && dataset::is_frame_complete(root.dir, cfg.split, scenario, cavs[k], frame))
              w.others.push_back(cavs[k]);
          }
          work.push_back(w);
        }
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
// the scene's GT union and the GT masks (checked against the protocol's grid); then
// the partners' input perturbed (latency, pose noise), the scene and GT untouched.
EvalFrame load_eval_frame(const EvalConfig& cfg, const Root& root, const WorkItem& w, bool clouds,
                          std::vector<std::size_t>& partners, std::vector<int>& partner_frames,
                          std::size_t& unheard) {
  const dataset::DatasetReader& reader = root.reader;
  EvalFrame f;
  f.split = cfg.split;
  f.scenario = w.scenario;
  f.frame = w.frame;
  f.area = cfg.area;
  f.mask_grid = root.grids.at(w.scenario);
  f.ego = reader.load_frame(cfg.split, w.scenario, w.ego, w.frame, clouds);
  // With latency the current partners' records only make the scene and GT: their
  // clouds are read from the delayed frame instead.
  const bool current_clouds = clouds && cfg.perturbation.latency_steps == 0;
  for (const auto cav : w.others)
    f.others.push_back(reader.load_frame(cfg.split, w.scenario, cav, w.frame, current_clouds));
  partners = scene_partners(f, cfg.partner_range_m, cfg.max_partners);
  f.gt = union_gt(f, cfg.area, partners);
  partner_frames = apply_latency(f, reader, root.recorded.at(w.scenario),
                                 cfg.perturbation.latency_steps, clouds, unheard);
  apply_pose_noise(f, cfg.perturbation);
  f.has_gt_masks = has_masks(root.dir, cfg.split, w.scenario, w.ego, w.frame);
  if (!f.has_gt_masks) return f;
  f.gt_masks = reader.load_masks(cfg.split, w.scenario, w.ego, w.frame);
  for (const Image* m : {&f.gt_masks.road, &f.gt_masks.lane, &f.gt_masks.vehicle}) {
    if (m->width != f.mask_grid.cols() || m->height != f.mask_grid.rows()) {
      throw Error(dataset::frame_file(root.dir, cfg.split, w.scenario, w.ego, w.frame, "_*.png"),
                  "mask is " + std::to_string(m->width) + "x" + std::to_string(m->height) +
                      " but data_protocol.yaml's mask_grid is " +
                      std::to_string(f.mask_grid.cols()) + "x" +
                      std::to_string(f.mask_grid.rows()));
    }
  }
  return f;
}

}  // namespace

EvalSummary run_eval(const EvalConfig& cfg, EvalMethod& method) {
  if (cfg.png_frames < 0) throw Error("eval", "png_frames < 0");
  if (cfg.data_dirs.empty()) throw Error("eval", "no dataset root given");
  if (cfg.perturbation.latency_steps < 0 || cfg.perturbation.skip_first_steps < 0)
    throw Error("eval", "latency_steps or skip_first_steps < 0");
  if (!(cfg.perturbation.pose_noise_m >= 0) || !(cfg.perturbation.pose_noise_deg >= 0))
    throw Error("eval", "pose noise sigma < 0");
  std::vector<Root> roots;
  for (const auto& dir : cfg.data_dirs) {
    const fs::path split_dir = fs::path(dir) / cfg.split;
    if (!fs::is_directory(split_dir))
      throw Error(split_dir.string(), "split not found in the dataset");
    for (const auto& r : roots)
      if (fs::equivalent(r.dir, dir)) throw Error(dir, "dataset root given twice");
    roots.push_back({dir, dataset::DatasetReader(dir), {}, {}});
  }
  create_output_dir(cfg.out_dir);

  EvalSummary summary;
  const std::vector<WorkItem> work = plan_work(cfg, roots, summary.frames_skipped_latency);
  if (work.empty())
    throw Error(cfg.data_dirs.front() + "/" + cfg.split, "no complete frames to evaluate");

  EvalScores scores(cfg);
  const std::string frames_path = (fs::path(cfg.out_dir) / "frames.jsonl").string();
  std::ofstream frames_out(frames_path, std::ios::trunc);
  if (!frames_out) throw Error(frames_path, "cannot open for writing");
  ProgressLine progress("eval " + method.name(), work.size(), "frames");
  for (std::size_t i = 0; i < work.size(); ++i) {
    const WorkItem& w = work[i];
    std::vector<std::size_t> partners;
    std::vector<int> partner_frames;
    const EvalFrame f = load_eval_frame(cfg, roots[w.root], w, method.needs_clouds(), partners,
                                        partner_frames, summary.partners_unheard_latency);
    const MethodOutput out = method.infer(f);
    nlohmann::json line = scores.add(w, i, f, out, partners.size(), method.name());
    line["partner_input_frames"] = partner_frames;    // f - latency for every heard partner
    frames_out << line.dump() << "\n" << std::flush;  // results as they come
    if (static_cast<int>(i) < cfg.png_frames) {
      const std::string prefix = roots.size() > 1 ? "r" + std::to_string(w.root) + "_" : "";
      const std::string png = (fs::path(cfg.out_dir) / ("bev_" + prefix + w.scenario + "_" +
                                                        dataset::frame_stem(w.frame) + ".png"))
                                  .string();
      write_eval_png(png, f, out, cfg.operating_score.value_or(0.0));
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
  write_file_atomic((fs::path(cfg.out_dir) / "pr_curves.json").string(), curves.dump() + "\n");
  write_file_atomic(summary.eval_json_path, j.dump(2) + "\n");
  spdlog::info("eval: {} frames of {} ({} roots) scored with {} -> {}", work.size(), cfg.split,
               roots.size(), method.name(), summary.eval_json_path);
  return summary;
}

}  // namespace coopsim::server
