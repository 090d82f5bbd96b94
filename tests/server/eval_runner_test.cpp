// run_eval with a method plugged in through the EvalMethod interface, the way model
// methods will be: it needs clouds, sends messages and returns boxes of its own.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "coopsim/common/error.hpp"
#include "coopsim/dataset/layout.hpp"
#include "coopsim/server/eval_runner.hpp"
#include "coopsim/test_support/synthetic_dataset.hpp"

namespace fs = std::filesystem;
using namespace coopsim;
using namespace coopsim::server;

namespace {

// Each partner sends 1000 + 10 * frame bytes; detections are the visible GT moved
// 0.1 m along x (IoU >= 0.95 for every synthetic box, so AP 1 at every threshold).
class ShiftedMethod : public EvalMethod {
 public:
  std::string name() const override { return "shifted"; }
  MethodOutput infer(const EvalFrame& f) override {
    EXPECT_GT(f.ego.cloud.size(), 0u);  // clouds are loaded for methods that need them
    EXPECT_EQ(f.others.size(), 1u);
    MethodOutput out;
    for (const auto& g : f.gt) {
      if (!g.visible) continue;
      BevBox b = g.box;
      b.x_m += 0.1;
      b.score = 0.9;
      out.boxes.push_back(b);
    }
    for (const auto& other : f.others)
      out.messages.push_back({std::to_string(other.cav_id) + "->" + std::to_string(f.ego.cav_id),
                              static_cast<std::uint64_t>(1000 + 10 * f.frame)});
    return out;
  }
};

class WrongGridMethod : public EvalMethod {
 public:
  std::string name() const override { return "wrong-grid"; }
  bool needs_clouds() const override { return false; }
  MethodOutput infer(const EvalFrame&) override {
    MethodOutput out;
    out.has_masks = true;
    out.masks = {Image(8, 8, 1, 0), Image(8, 8, 1, 0), Image(8, 8, 1, 0)};
    return out;
  }
};

}  // namespace

TEST(EvalRunner, PluggedMethodGetsBytesAndApScored) {
  const fs::path root =
      fs::temp_directory_path() / ("coopsim_eval_runner_" + std::to_string(::getpid()));
  fs::remove_all(root);
  dataset::SyntheticSpec spec;
  spec.num_frames = 3;
  dataset::write_synthetic_dataset((root / "data").string(), spec);
  EvalConfig cfg;
  cfg.data_dirs = {(root / "data").string()};
  cfg.out_dir = (root / "out").string();
  cfg.png_frames = 0;
  ShiftedMethod method;
  const EvalSummary s = run_eval(cfg, method);
  EXPECT_EQ(s.frames, 3u);
  for (const auto& ap : s.ap) EXPECT_DOUBLE_EQ(ap.value, 1.0);
  // Messages of 1000, 1010, 1020 bytes.
  ASSERT_TRUE(s.bytes_per_message.has_value());
  EXPECT_EQ(s.bytes_per_message->count, 3u);
  EXPECT_DOUBLE_EQ(s.bytes_per_message->mean, 1010.0);
  EXPECT_DOUBLE_EQ(s.bytes_per_message->total, 3030.0);
  EXPECT_FALSE(s.seg[0].defined);  // the method returned no masks
  std::ifstream in(root / "out" / "eval.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["bytes_per_link"]["1->0"]["max"], 1020.0);
  EXPECT_EQ(j["bytes_per_frame"]["p50"], 1010.0);
  EXPECT_TRUE(j["seg_iou"]["road"]["value"].is_null());
  EXPECT_EQ(j["seg_iou"]["road"]["reason"], "no masks scored");
  EXPECT_TRUE(j["pngs"].empty());

  // Masks on the wrong grid: an Error naming the method and the frame.
  WrongGridMethod wrong;
  try {
    run_eval(cfg, wrong);
    ADD_FAILURE() << "no error for 8x8 masks on a 64x64 grid";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("wrong-grid synthetic/000000"), std::string::npos)
        << e.what();
  }
  fs::remove_all(root);
}

// Every CAV as the ego in turn, the strided subset, and the by-partners buckets.
TEST(EvalRunner, AllEgosStridedSubsetAndPartnerBuckets) {
  const fs::path root =
      fs::temp_directory_path() / ("coopsim_eval_all_egos_" + std::to_string(::getpid()));
  fs::remove_all(root);
  dataset::SyntheticSpec spec;
  spec.num_frames = 4;
  dataset::write_synthetic_dataset((root / "data").string(), spec);
  EvalConfig cfg;
  cfg.data_dirs = {(root / "data").string()};
  cfg.out_dir = (root / "out").string();
  cfg.png_frames = 0;
  ShiftedMethod method;

  cfg.egos = EgoRule::kAll;
  cfg.partner_range_m = 1e6;  // every other CAV counts as in range
  const EvalSummary all = run_eval(cfg, method);
  EXPECT_EQ(all.frames, 4u * spec.num_cavs);
  ASSERT_EQ(all.by_partners.count("1+"), 1u);
  EXPECT_EQ(all.by_partners.count("0"), 0u);
  EXPECT_EQ(all.by_partners.at("1+").frames, all.frames);
  EXPECT_DOUBLE_EQ(all.by_partners.at("1+").ap[1].value, 1.0);
  std::ifstream in(root / "out" / "eval.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["ego_rule"], "every CAV in turn");
  EXPECT_EQ(j["ap_by_partners"]["1+"]["frames"], all.frames);

  const auto visible_gt = [&] {
    std::ifstream frames(root / "out" / "frames.jsonl");
    std::string row;
    long long n = 0;
    while (std::getline(frames, row))
      n += nlohmann::json::parse(row)["gt_visible"].get<long long>();
    return n;
  };
  const long long visible_with_partners = visible_gt();

  cfg.partner_range_m = 1e-6;  // nobody is in range: every frame is alone
  cfg.max_frames = 3;
  const EvalSummary few = run_eval(cfg, method);
  EXPECT_EQ(few.frames, 3u);
  ASSERT_EQ(few.by_partners.count("0"), 1u);
  EXPECT_EQ(few.by_partners.at("0").frames, 3u);
  std::ifstream lines(root / "out" / "frames.jsonl");
  std::string line;
  std::set<std::int64_t> egos;
  while (std::getline(lines, line)) egos.insert(nlohmann::json::parse(line)["ego"].get<int>());
  EXPECT_EQ(egos.size(), 2u) << "the strided subset keeps both egos";
  // Alone, only the ego's own sightings are GT: never more than with its partners.
  cfg.max_frames = 0;
  run_eval(cfg, method);
  EXPECT_LE(visible_gt(), visible_with_partners);
  fs::remove_all(root);
}

namespace {

// Records what it is handed about the partners (id, pose, time) and returns the
// visible GT as boxes, so AP is 1 whatever the partners' input.
class RecordingMethod : public EvalMethod {
 public:
  struct Seen {
    std::int64_t id;
    Pose pose;
    double time_s;
    int frame;
  };
  std::string name() const override { return "recording"; }
  MethodOutput infer(const EvalFrame& f) override {
    for (const auto& o : f.others) seen.push_back({o.cav_id, o.lidar_pose, o.time_s, f.frame});
    gt_counts.push_back(f.gt.size());
    MethodOutput out;
    for (const auto& g : f.gt) {
      if (!g.visible) continue;
      out.boxes.push_back(g.box);
      out.boxes.back().score = 0.8;
    }
    return out;
  }
  std::vector<Seen> seen;
  std::vector<std::size_t> gt_counts;
};

std::vector<nlohmann::json> read_lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<nlohmann::json> out;
  for (std::string row; std::getline(in, row);) out.push_back(nlohmann::json::parse(row));
  return out;
}

struct TempRoot {
  explicit TempRoot(const std::string& name)
      : path(fs::temp_directory_path() / (name + std::to_string(::getpid()))) {
    fs::remove_all(path);
  }
  ~TempRoot() { fs::remove_all(path); }
  fs::path path;
};

}  // namespace

// Two roots (two seeds) pooled: the frames are the union, every line names its root,
// and the bootstrap counts the time steps of both.
TEST(EvalRunner, PooledRootsAreTheUnionOfTheirFrames) {
  const TempRoot tmp("coopsim_eval_pooled_");
  dataset::SyntheticSpec a, b;
  a.num_frames = 3;
  b.num_frames = 2;
  b.seed = 2;
  const std::string ra = (tmp.path / "seed1").string(), rb = (tmp.path / "seed2").string();
  dataset::write_synthetic_dataset(ra, a);
  dataset::write_synthetic_dataset(rb, b);
  EvalConfig cfg;
  cfg.out_dir = (tmp.path / "out").string();
  cfg.png_frames = 0;
  cfg.egos = EgoRule::kAll;
  cfg.bootstrap_replicates = 50;
  RecordingMethod m;
  cfg.data_dirs = {ra};
  const std::size_t frames_a = run_eval(cfg, m).frames;
  cfg.data_dirs = {rb};
  const std::size_t frames_b = run_eval(cfg, m).frames;
  cfg.data_dirs = {ra, rb};
  const EvalSummary both = run_eval(cfg, m);
  EXPECT_EQ(frames_a, 6u);
  EXPECT_EQ(frames_b, 4u);
  EXPECT_EQ(both.frames, frames_a + frames_b);
  EXPECT_EQ(both.time_steps, 5u) << "2 CAVs per time step: 3 + 2 time steps";
  ASSERT_TRUE(both.ci.has_value());
  EXPECT_EQ(both.ci->time_steps, 5u);
  std::set<std::tuple<std::string, int, std::int64_t>> keys;
  for (const auto& l : read_lines(tmp.path / "out" / "frames.jsonl"))
    keys.insert(
        {l["root"].get<std::string>(), l["frame"].get<int>(), l["ego"].get<std::int64_t>()});
  EXPECT_EQ(keys.size(), both.frames) << "no frame lost or doubled";
  EXPECT_EQ(keys.count({rb, 1, 1}), 1u);
  EXPECT_EQ(keys.count({rb, 2, 0}), 0u) << "seed 2 has frames 0 and 1 only";
  cfg.data_dirs = {ra, ra};
  EXPECT_THROW(run_eval(cfg, m), Error) << "a root given twice";
}

// Pose noise 0 hands the exact poses; noise moves them, deterministically per seed,
// and never the GT.
TEST(EvalRunner, PoseNoiseZeroIsExactAndNoiseLeavesGtAlone) {
  const TempRoot tmp("coopsim_eval_noise_");
  dataset::SyntheticSpec spec;
  spec.num_frames = 3;
  dataset::write_synthetic_dataset((tmp.path / "data").string(), spec);
  EvalConfig cfg;
  cfg.data_dirs = {(tmp.path / "data").string()};
  cfg.out_dir = (tmp.path / "out").string();
  cfg.png_frames = 0;
  cfg.bootstrap_replicates = 0;
  RecordingMethod plain, zero, noisy, noisy_again;
  run_eval(cfg, plain);
  cfg.perturbation.pose_noise_m = 0.0;
  cfg.perturbation.pose_noise_deg = 0.0;
  cfg.perturbation.noise_seed = 99;
  run_eval(cfg, zero);
  cfg.perturbation.pose_noise_m = 0.5;
  cfg.perturbation.pose_noise_deg = 1.0;
  run_eval(cfg, noisy);
  run_eval(cfg, noisy_again);
  ASSERT_EQ(plain.seen.size(), 3u);
  ASSERT_EQ(zero.seen.size(), 3u);
  ASSERT_EQ(noisy.seen.size(), 3u);
  for (std::size_t i = 0; i < plain.seen.size(); ++i) {
    EXPECT_EQ(zero.seen[i].pose.x_m, plain.seen[i].pose.x_m);  // bit for bit
    EXPECT_EQ(zero.seen[i].pose.y_m, plain.seen[i].pose.y_m);
    EXPECT_EQ(zero.seen[i].pose.yaw_rad, plain.seen[i].pose.yaw_rad);
    const double dx = noisy.seen[i].pose.x_m - plain.seen[i].pose.x_m;
    EXPECT_NE(dx, 0.0);
    EXPECT_LT(std::abs(dx), 0.5 * 6) << "a 6-sigma draw";
    EXPECT_NE(noisy.seen[i].pose.yaw_rad, plain.seen[i].pose.yaw_rad);
    EXPECT_EQ(noisy.seen[i].pose.z_m, plain.seen[i].pose.z_m);
    EXPECT_EQ(noisy_again.seen[i].pose.x_m, noisy.seen[i].pose.x_m) << "seeded";
  }
  EXPECT_EQ(noisy.gt_counts, plain.gt_counts);
}

// Latency K: the partner's record is that of frame f - K (checked through its time and
// frames.jsonl); frames before the recording's K-th are skipped and counted; a dataset
// without the delayed frame at all is an Error naming it.
TEST(EvalRunner, LatencyReadsThePartnersFrameKStepsEarlier) {
  const TempRoot tmp("coopsim_eval_latency_");
  dataset::SyntheticSpec spec;
  spec.num_frames = 5;
  const std::string data = (tmp.path / "data").string();
  dataset::write_synthetic_dataset(data, spec);
  EvalConfig cfg;
  cfg.data_dirs = {data};
  cfg.out_dir = (tmp.path / "out").string();
  cfg.png_frames = 0;
  cfg.bootstrap_replicates = 0;
  cfg.perturbation.latency_steps = 2;
  RecordingMethod m;
  const EvalSummary s = run_eval(cfg, m);
  EXPECT_EQ(s.frames, 3u);  // frames 2, 3, 4
  EXPECT_EQ(s.frames_skipped_latency, 2u);
  EXPECT_EQ(s.partners_unheard_latency, 0u);
  ASSERT_EQ(m.seen.size(), 3u);
  for (const auto& seen : m.seen)
    EXPECT_NEAR(seen.time_s, (seen.frame - 2) * spec.step_s, 1e-9) << "frame " << seen.frame;
  for (const auto& l : read_lines(tmp.path / "out" / "frames.jsonl")) {
    ASSERT_EQ(l["partner_input_frames"].size(), 1u);
    EXPECT_EQ(l["partner_input_frames"][0], l["frame"].get<int>() - 2);
  }
  // A sweep's K = 0 row with --skip-first-steps 2 scores the same frames, undelayed.
  cfg.perturbation.latency_steps = 0;
  cfg.perturbation.skip_first_steps = 2;
  RecordingMethod undelayed;
  EXPECT_EQ(run_eval(cfg, undelayed).frames, 3u);
  for (const auto& seen : undelayed.seen) EXPECT_NEAR(seen.time_s, seen.frame * spec.step_s, 1e-9);
  cfg.perturbation.latency_steps = 2;
  cfg.perturbation.skip_first_steps = 0;
  // The partner's frame 1 missing: at frame 3 it is not heard.
  fs::remove(dataset::frame_file(data, "test", "synthetic", 1, 1, ".yaml"));
  RecordingMethod m2;
  const EvalSummary s2 = run_eval(cfg, m2);
  EXPECT_EQ(s2.partners_unheard_latency, 1u);
  EXPECT_EQ(m2.seen.size(), 2u);
  // No CAV has frame 1: the dataset was not sampled every step.
  fs::remove(dataset::frame_file(data, "test", "synthetic", 0, 1, ".yaml"));
  RecordingMethod m3;
  try {
    run_eval(cfg, m3);
    ADD_FAILURE() << "no error without the delayed frame";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs frame 000001"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--every 1"), std::string::npos) << e.what();
  }
}
