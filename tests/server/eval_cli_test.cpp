// Runs the built `coopsim eval` on a synthetic dataset and checks the numbers a
// correct scorer must give (see eval_gt_methods.hpp for the perturbations).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "coopsim/test_support/synthetic_dataset.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

class EvalCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("coopsim_eval_cli_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    coopsim::dataset::SyntheticSpec spec;  // 2 CAVs, 5 vehicles: 6 visible GT in the area
    spec.num_frames = 4;
    coopsim::dataset::write_synthetic_dataset((root_ / "data").string(), spec);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  // Runs coopsim with `args`, returns the exit code; output goes to out_/log.txt.
  int run(const std::string& name, const std::string& args) {
    out_ = root_ / name;
    fs::create_directories(out_);
    const std::string cmd = std::string(COOPSIM_BINARY_DIR) + "/bin/coopsim eval --data " +
                            (root_ / "data").string() + " --out " + out_.string() + " " + args +
                            " > " + (out_ / "log.txt").string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  json eval_json() const {
    std::ifstream in(out_ / "eval.json");
    return json::parse(in);
  }
  std::string log() const {
    std::ifstream in(out_ / "log.txt");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

  static fs::path root_;
  fs::path out_;
};
fs::path EvalCli::root_;

}  // namespace

TEST_F(EvalCli, GroundTruthScoresOne) {
  ASSERT_EQ(run("gt", "--method gt --png-frames 2"), 0) << log();
  const json j = eval_json();
  EXPECT_EQ(j["method"], "gt");
  EXPECT_EQ(j["frames"], 4);
  EXPECT_EQ(j["ap_sorting"], "global");
  for (const char* t : {"0.3", "0.5", "0.7"}) {
    EXPECT_EQ(j["ap"][t]["value"], 1.0) << t;
    EXPECT_EQ(j["ap"][t]["num_gt"], 24);  // 6 visible per frame; 901 is outside the area
    EXPECT_EQ(j["ap"][t]["ignored"], 4);  // the invisible parked car, predicted by gt
    EXPECT_EQ(j["ap"][t]["fp"], 0);
    EXPECT_EQ(j["ap_per_frame"][t]["value"], 1.0);
  }
  for (const char* c : {"vehicle", "road", "lane"}) EXPECT_EQ(j["seg_iou"][c]["value"], 1.0) << c;
  EXPECT_TRUE(j["bytes_per_message"].is_null());
  EXPECT_EQ(j["bytes_reason"], "method sent no messages");
  ASSERT_EQ(j["pngs"].size(), 2u);
  for (const auto& p : j["pngs"]) EXPECT_TRUE(fs::exists(out_ / p.get<std::string>()));
  std::ifstream frames(out_ / "frames.jsonl");
  int lines = 0;
  for (std::string line; std::getline(frames, line); ++lines)
    EXPECT_EQ(json::parse(line)["gt_visible"], 6);
  EXPECT_EQ(lines, 4);
  // Every time step scores 1: the interval is degenerate, printed next to the number.
  EXPECT_NE(log().find("AP@0.7 1.000 [1.000, 1.000]"), std::string::npos) << log();
  EXPECT_EQ(j["ap70_ci"], json::array({1.0, 1.0}));
  EXPECT_EQ(j["bootstrap"]["replicates"], 1000);
  EXPECT_EQ(j["bootstrap"]["time_steps"], 4);
}

TEST_F(EvalCli, DroppingHalfTheBoxesHalvesAp) {
  // 3 of 6 visible boxes kept per frame, all TPs at precision 1: AP = 12 / 24.
  ASSERT_EQ(run("drop", "--method gt-perturbed --drop-fraction 0.5 --seed 3"), 0) << log();
  const json j = eval_json();
  for (const char* t : {"0.3", "0.5", "0.7"}) {
    EXPECT_DOUBLE_EQ(j["ap"][t]["value"].get<double>(), 0.5) << t;
    EXPECT_EQ(j["ap"][t]["tp"], 12);
  }
  EXPECT_EQ(j["method_settings"]["drop_fraction"], 0.5);
  // The vehicle mask is re-rendered from the kept boxes: strictly below 1.
  const double iou = j["seg_iou"]["vehicle"]["value"].get<double>();
  EXPECT_GT(iou, 0.1);
  EXPECT_LT(iou, 0.9);
  EXPECT_EQ(j["seg_iou"]["road"]["value"], 1.0);
  // Per frame it is 0.5 in every frame too.
  ASSERT_EQ(run("drop_pf", "--method gt-perturbed --drop-fraction 0.5 --seed 3 --ap-per-frame"), 0);
  EXPECT_EQ(eval_json()["ap_sorting"], "per_frame");
  EXPECT_DOUBLE_EQ(eval_json()["ap"]["0.5"]["value"].get<double>(), 0.5);
}

TEST_F(EvalCli, LowScoredFalsePositivesLeaveVocApAtOne) {
  // FP scores lie below every TP: precision only falls after full recall.
  ASSERT_EQ(run("fp", "--method gt-perturbed --fp-per-frame 3"), 0) << log();
  const json j = eval_json();
  EXPECT_DOUBLE_EQ(j["ap"]["0.5"]["value"].get<double>(), 1.0);
  EXPECT_EQ(j["ap"]["0.5"]["tp"], 24);
  EXPECT_EQ(j["ap"]["0.5"]["fp"].get<int>() + j["ap"]["0.5"]["ignored"].get<int>(), 12 + 4);
}

TEST_F(EvalCli, PositionNoiseHurtsTightThresholdsMost) {
  ASSERT_EQ(run("noise", "--method gt-perturbed --pos-sigma-m 0.4"), 0) << log();
  const json j = eval_json();
  const double ap3 = j["ap"]["0.3"]["value"], ap7 = j["ap"]["0.7"]["value"];
  EXPECT_GT(ap3, 0.9);
  EXPECT_LT(ap7, ap3);
  EXPECT_LT(ap7, 0.8);
}

TEST_F(EvalCli, NoGroundTruthInAreaIsNullNotNaN) {
  ASSERT_EQ(run("tiny", "--method gt --eval-range-m 0.5"), 0) << log();
  const json j = eval_json();
  EXPECT_TRUE(j["ap"]["0.5"]["value"].is_null());
  EXPECT_EQ(j["ap"]["0.5"]["defined"], false);
  EXPECT_EQ(j["ap"]["0.5"]["reason"], "no visible ground truth in the evaluation area");
  EXPECT_NE(log().find("AP@0.5 n/a"), std::string::npos) << log();
}

TEST_F(EvalCli, BadInputGivesExitCodesAndNames) {
  EXPECT_EQ(run("bad1", "--method nosuch"), 2);
  EXPECT_NE(log().find("nosuch"), std::string::npos) << log();
  EXPECT_EQ(run("bad2", "--method gt --drop-fraction 0.5"), 2) << log();
  EXPECT_EQ(run("bad3", "--method gt-perturbed --drop-fraction 1.5"), 2) << log();
  EXPECT_EQ(run("bad4", "--method gt --weights w.pt"), 2) << log();
  EXPECT_EQ(run("bad5", "--method gt --split train"), 1) << log();
  EXPECT_NE(log().find("train"), std::string::npos) << log();
  EXPECT_NE(log().find("split not found"), std::string::npos) << log();
}

// Two --data roots pooled, intervals seeded and copied into --append-to rows.
TEST_F(EvalCli, PooledRootsBootstrapIntervalsAndAppendedRows) {
  const fs::path second = root_ / "data_seed2";
  coopsim::dataset::SyntheticSpec spec;
  spec.num_frames = 3;
  spec.seed = 2;
  coopsim::dataset::write_synthetic_dataset(second.string(), spec);
  const std::string args = "--method gt-perturbed --pos-sigma-m 0.3 --seed 4 --egos all --data " +
                           second.string() + " --bootstrap 300 --bootstrap-seed 5 --append-to " +
                           (root_ / "rows.json").string() + " --append-key noisy";
  ASSERT_EQ(run("pooled", args), 0) << log();
  const json j = eval_json();
  EXPECT_EQ(j["frames"], 2 * (4 + 3));
  EXPECT_EQ(j["time_steps"], 4 + 3);
  EXPECT_EQ(j["data"].size(), 2u);
  const double ap70 = j["ap70"], lo = j["ap70_ci"][0], hi = j["ap70_ci"][1];
  EXPECT_LE(lo, ap70);
  EXPECT_GE(hi, ap70);
  EXPECT_LT(lo, hi) << "position noise differs between time steps";
  EXPECT_EQ(j["ap"]["0.7"]["ci95"], j["ap70_ci"]);
  ASSERT_TRUE(j["seg_iou"]["vehicle"]["ci95"].is_array());
  ASSERT_TRUE(j["ap_by_partners"]["1+"]["ap70_ci"].is_array());
  // Same seed, same interval.
  ASSERT_EQ(run("pooled_again", args), 0) << log();
  EXPECT_EQ(eval_json()["ap70_ci"], j["ap70_ci"]);
  std::ifstream in(root_ / "rows.json");
  const json row = json::parse(in)["noisy"];
  EXPECT_EQ(row["ap70_ci"], j["ap70_ci"]);
  EXPECT_EQ(row["ap50_ci"], j["ap50_ci"]);
  EXPECT_EQ(row["by_partners"]["1+"]["ap70_ci"], j["ap_by_partners"]["1+"]["ap70_ci"]);
  EXPECT_EQ(row["iou_vehicle_ci"], j["seg_iou"]["vehicle"]["ci95"]);
  EXPECT_EQ(row["time_steps"], 7);
  EXPECT_EQ(row["data"].size(), 2u);
  // --bootstrap 0: no intervals, null rather than made up.
  ASSERT_EQ(run("no_boot", "--method gt --bootstrap 0"), 0) << log();
  EXPECT_TRUE(eval_json()["ap70_ci"].is_null());
  EXPECT_TRUE(eval_json()["bootstrap"].is_null());
  EXPECT_NE(log().find("AP@0.7 1.000 IoU(vehicle)"), std::string::npos) << log();
  EXPECT_EQ(log().find("bootstrap over"), std::string::npos) << log();
}

// The robustness sweep's rows (method + perturbation) become the two plots.
TEST_F(EvalCli, RobustnessRowsArePlotted) {
  const std::string rows = (root_ / "sweep.json").string();
  ASSERT_EQ(run("sweep0", "--method gt --bootstrap 0 --append-to " + rows + " --append-key gt_0"),
            0)
      << log();
  ASSERT_EQ(run("sweep1",
                "--method gt --bootstrap 0 --pose-noise-m 0.4 --pose-noise-deg 0.4 "
                "--append-to " +
                    rows + " --append-key gt_noise0.4"),
            0)
      << log();
  ASSERT_EQ(run("sweep2", "--method gt --bootstrap 0 --latency-steps 1 --append-to " + rows +
                              " --append-key gt_latency1"),
            0)
      << log();
  std::ifstream in(rows);
  const json all = json::parse(in);
  EXPECT_EQ(all["gt_noise0.4"]["perturbation"]["pose_noise_m"], 0.4);
  EXPECT_EQ(all["gt_latency1"]["perturbation"]["latency_steps"], 1);
  EXPECT_EQ(all["gt_latency1"]["frames"], 3) << "frame 0 has no frame before it";
  EXPECT_EQ(all["gt_0"]["method"], "gt");
  const std::string cmd = std::string(COOPSIM_BINARY_DIR) + "/bin/coopsim eval --plot-robustness " +
                          rows + " --out " + (root_ / "plots").string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_GT(fs::file_size(root_ / "plots" / "robustness_noise.png"), 1000u);
  EXPECT_GT(fs::file_size(root_ / "plots" / "robustness_latency.png"), 1000u);
  std::ifstream svg(root_ / "plots" / "robustness_noise.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), {});
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find(">gt</text>"), std::string::npos) << "legend names the method";
}

// A message sweep's rows become one AP-vs-KB picture; a row without its numbers is an
// error naming the file.
TEST_F(EvalCli, SweepRowsArePlottedAgainstBytes) {
  const fs::path rows = root_ / "msg_sweep.json";
  {
    std::ofstream out(rows);
    out << R"({"core_ratio_1.0": {"kb_per_message": 34.1, "ap50": 0.69, "ap70": 0.47},
               "core_ratio_0.3": {"kb_per_message": 11.8, "ap50": 0.61, "ap70": 0.42},
               "core_fp16_ratio_1.0": {"kb_per_message": 66.0, "ap50": 0.69, "ap70": 0.47,
                                       "settings": {"wire_values": "fp16"}}})";
  }
  const std::string bin = std::string(COOPSIM_BINARY_DIR) + "/bin/coopsim eval --plot-sweep ";
  const std::string out = " --out " + (root_ / "sweep_plot").string() + " > " +
                          (root_ / "sweep_plot.log").string() + " 2>&1";
  ASSERT_EQ(std::system((bin + rows.string() + out).c_str()), 0);
  EXPECT_GT(fs::file_size(root_ / "sweep_plot" / "ap_vs_kb.png"), 1000u);

  const fs::path bad = root_ / "bad_sweep.json";
  std::ofstream(bad) << R"({"core_ratio_1.0": {"ap70": 0.47}})";
  const int rc = std::system((bin + bad.string() + out).c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 1);
  std::ifstream log_in(root_ / "sweep_plot.log");
  const std::string text((std::istreambuf_iterator<char>(log_in)), {});
  EXPECT_NE(text.find(bad.string()), std::string::npos) << text;
  EXPECT_NE(text.find("lacks kb_per_message"), std::string::npos) << text;

  // Every method's figure: the rows as points, the sweep as core's curve; its options
  // alone are a usage error, not a silent scoring run.
  const std::string methods = std::string(COOPSIM_BINARY_DIR) + "/bin/coopsim eval --plot-methods ";
  ASSERT_EQ(std::system((methods + rows.string() + " --with-sweep " + rows.string() + out).c_str()),
            0);
  EXPECT_GT(fs::file_size(root_ / "sweep_plot" / "ap70_vs_kb_methods.svg"), 1000u);
  const int alone = std::system(
      (std::string(COOPSIM_BINARY_DIR) + "/bin/coopsim eval --with-sweep " + rows.string() + out)
          .c_str());
  EXPECT_EQ(WEXITSTATUS(alone), 2);
}
