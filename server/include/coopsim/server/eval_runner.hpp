#pragma once
// Offline scoring of a method on a dataset split (`coopsim eval`).
//
// Protocol (OpenCOOD's, the default): in each scenario the first CAV in numeric order
// is the ego; every complete frame of the ego is one evaluation frame. The ego's scene
// is the ego and the CAVs within partner_range_m (at most max_partners, nearest first).
// EgoRule::kAll makes every CAV the ego in turn (every complete CAV-frame is an evaluation frame):
// with CAVs that drive apart, the first CAV alone meets few partners, and fusion is
// only measured where there is someone to fuse with. AP is also reported per bucket of
// partners in range (other CAVs within partner_range_m of the ego, the model methods'
// rule: "0" and "1+"), the same buckets for every method, so the gain of fusion is
// visible where it can exist. The GT is the scene rule of
// dataset/scene_ground_truth.hpp (vehicles the ego's or a scene partner's lidar hit),
// in the ego's lidar frame. Boxes are scored by DetectionAccumulator,
// masks by SegIouAccumulator (when the dataset has masks and the method returns them),
// messages by ByteStats.
//
// Several dataset roots (e.g. one per SUMO seed) are pooled: the frames of every root,
// each keyed by its time step (root, scenario, frame). Intervals: a percentile
// bootstrap over those time steps (bootstrap.hpp), next to every AP and IoU.
//
// AP uses the method's whole precision/recall curve: model methods decode down to a
// low score floor (jobs/eval_model_method.hpp), and precision/recall at the method's
// operating score threshold are reported beside it (operating_score).
//
// Robustness (the CORE paper's pose-error and latency study): PartnerPerturbation
// changes only what the method is handed about its partners, after the scene, the GT
// and the buckets were made from the true current records (eval_partner_input.hpp).
//
// Outputs in out_dir, written as they come: frames.jsonl (one line per frame, flushed,
// with its root and the frame each partner's input came from), then eval.json
// (summary), pr_curves.json (precision/recall per threshold) and
// bev_<scenario>_<frame>.png for the first png_frames frames (GT green, invisible GT
// grey, predictions at or above the operating score red, evaluation area blue, over
// the GT road/lane masks).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "coopsim/common/partners.hpp"
#include "coopsim/server/ap_accumulator.hpp"
#include "coopsim/server/bootstrap.hpp"
#include "coopsim/server/comm_stats.hpp"
#include "coopsim/server/eval_method.hpp"
#include "coopsim/server/seg_iou.hpp"

namespace coopsim::server {

enum class EgoRule { kFirst, kAll };

// What the method is handed about each partner (the paper's robustness study).
struct PartnerPerturbation {
  // Gaussian noise on the partner's lidar pose: x and y with sigma pose_noise_m, the
  // heading with sigma pose_noise_deg; one draw per (noise_seed, scenario, frame,
  // partner id), so every ego hears the same wrong pose, as from one broadcast.
  // Both 0: the poses are handed over untouched (bit for bit).
  double pose_noise_m = 0.0;
  double pose_noise_deg = 0.0;
  std::uint64_t noise_seed = 1;
  // The partner's cloud and pose from frame f - latency_steps (steps of the dataset's
  // simulation, 100 ms each; needs a dataset sampled every step). Ego-frames whose
  // delayed time step precedes the scenario's recording are skipped and counted; a
  // partner whose delayed frame alone is missing (not a CAV with data yet) is not
  // heard, and counted; a dataset with no delayed frame at all is an Error.
  int latency_steps = 0;
  // Ego-frames within max(latency_steps, skip_first_steps) steps of the recording's
  // start are skipped: a latency sweep passes its largest K, so every K is scored on
  // the same frames.
  int skip_first_steps = 0;
  bool any() const { return pose_noise_m > 0 || pose_noise_deg > 0 || latency_steps > 0; }
};

struct EvalConfig {
  std::vector<std::string> data_dirs;  // dataset roots, pooled (one per SUMO seed, say)
  std::string split = "test";
  std::string out_dir = "runs/eval";
  EvalArea area;
  ApSorting sorting = ApSorting::kGlobal;
  std::vector<double> thresholds = {0.3, 0.5, 0.7};
  int png_frames = 2;  // >= 0
  EgoRule egos = EgoRule::kFirst;
  // The ego's scene: the CAVs within partner_range_m, nearest first, at most
  // max_partners (the model methods' partner rule). Their records join the GT union
  // and they make the by-partners buckets.
  double partner_range_m = PartnerRule::kDefaultRangeM;  // common/partners.hpp
  int max_partners = PartnerRule::kDefaultMaxPartners;
  // 0: every evaluation frame; else an evenly strided subset of this many (deterministic).
  std::size_t max_frames = 0;
  // Percentile bootstrap over time steps: replicates (0: no intervals) and its seed.
  std::size_t bootstrap_replicates = 1000;
  std::uint64_t bootstrap_seed = 1;
  // The method's operating score threshold (its detection.score_threshold): precision
  // and recall there are reported next to AP; empty for methods without one.
  std::optional<double> operating_score;
  PartnerPerturbation perturbation;
};

struct EvalSummary {
  std::size_t frames = 0;
  std::size_t time_steps = 0;  // distinct (root, scenario, frame) among the frames
  std::vector<ApResult> ap;    // [threshold], the configured sorting
  SegIouResult seg[kNumSegClasses];
  // Per bucket of partners in range ("0", "1+"): frames and AP per threshold.
  struct Bucket {
    std::size_t frames = 0;
    std::vector<ApResult> ap;
  };
  std::map<std::string, Bucket> by_partners;
  std::optional<BootstrapResult> ci;  // when bootstrap_replicates > 0
  // [threshold] at EvalConfig::operating_score, when given.
  std::vector<DetectionAccumulator::OperatingPoint> operating;
  // Latency: ego-frames skipped (delayed step before the recording) and partner
  // inputs not heard (their delayed frame missing).
  std::size_t frames_skipped_latency = 0, partners_unheard_latency = 0;
  std::optional<StatsSummary> bytes_per_message;  // empty when the method sent nothing
  std::string eval_json_path;
  std::vector<std::string> png_paths;
};

EvalSummary run_eval(const EvalConfig& config, EvalMethod& method);

}  // namespace coopsim::server
