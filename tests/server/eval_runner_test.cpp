// run_eval with a method plugged in through the EvalMethod interface, the way model
// methods will be: it needs clouds, sends messages and returns boxes of its own.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "coopsim/common/error.hpp"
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
  cfg.data_dir = (root / "data").string();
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
  cfg.data_dir = (root / "data").string();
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
