// `coopsim train` and the model methods of `coopsim eval`, run as the built binary on
// a tiny synthetic dataset (test_support/synthetic_dataset.hpp: 2 CAVs 15 m apart) with a small
// grid so that two epochs take seconds.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "coopsim/test_support/synthetic_dataset.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kSmallConfig = R"(# 25.6 m square, 0.4 m cells: 64 x 64
bev:
  grid: {x_min_m: -12.8, x_max_m: 12.8, y_min_m: -12.8, y_max_m: 12.8, cell_m: 0.4}
network:
  feature_channels: 8
  message_channels: 8
  seg_channels: 8
  recon_channels: 8
)";

class TrainEvalCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("coopsim_train_cli_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    for (const char* split : {"train", "val", "test"}) {
      coopsim::dataset::SyntheticSpec spec;
      spec.split = split;
      spec.num_frames = 2;
      coopsim::dataset::write_synthetic_dataset((root_ / "data").string(), spec);
    }
    std::ofstream(root_ / "small.yaml") << kSmallConfig;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  // Runs `coopsim <args>`; output to root_/<log>.txt; returns the exit code.
  int run(const std::string& log, const std::string& args) {
    log_ = root_ / (log + ".txt");
    const std::string cmd =
        std::string(COOPSIM_BINARY_DIR) + "/bin/coopsim " + args + " > " + log_.string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string log() const { return read(log_); }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  static std::string data() { return "--data " + (root_ / "data").string(); }
  static std::string small() { return " --config " + (root_ / "small.yaml").string(); }
  static std::vector<std::string> lines(const fs::path& p) {
    std::vector<std::string> out;
    std::istringstream in(read(p));
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }
  // Trains `method` for `epochs` into root_/<method>.pt once per suite.
  void train_once(const std::string& method) {
    if (fs::exists(root_ / (method + ".pt"))) return;
    ASSERT_EQ(run("train_" + method, "train " + data() + " --method " + method + " --out " +
                                         (root_ / (method + ".pt")).string() +
                                         " --epochs 2 --threads 1 --quiet" + small()),
              0)
        << log();
  }

  static fs::path root_;
  fs::path log_;
};
fs::path TrainEvalCli::root_;

}  // namespace

TEST_F(TrainEvalCli, TrainWritesCheckpointAndLossCurve) {
  train_once("core");
  EXPECT_TRUE(fs::is_regular_file(root_ / "core.pt"));
  EXPECT_TRUE(fs::is_regular_file(root_ / "core.loss.png"));
  EXPECT_TRUE(fs::is_regular_file(root_ / "core.pt.train" / "last.pt"));
  const auto csv = lines(root_ / "core.loss.csv");
  ASSERT_EQ(csv.size(), 3u);  // header + 2 epochs
  EXPECT_EQ(csv[1].substr(0, 2), "1,");
  EXPECT_EQ(csv[2].substr(0, 2), "2,");
  // 2 CAVs x 2 frames, every CAV an ego.
  EXPECT_NE(read(root_ / "train_core.txt").find("4 training samples (train), 4 validation"),
            std::string::npos)
      << read(root_ / "train_core.txt");
}

TEST_F(TrainEvalCli, ResumeContinuesFromTheCheckpoint) {
  train_once("none");
  const auto before = lines(root_ / "none.loss.csv");
  ASSERT_EQ(before.size(), 3u);
  ASSERT_EQ(run("resume_none", "train " + data() + " --method none --out " +
                                   (root_ / "none.pt").string() +
                                   " --epochs 3 --threads 1 --quiet --resume" + small()),
            0)
      << log();
  const auto after = lines(root_ / "none.loss.csv");
  ASSERT_EQ(after.size(), 4u);  // the two epochs kept, one more trained
  EXPECT_EQ(after[1], before[1]);
  EXPECT_EQ(after[2], before[2]);
  EXPECT_EQ(after[3].substr(0, 2), "3,");
  EXPECT_NE(log().find("epochs 3"), std::string::npos) << log();
}

TEST_F(TrainEvalCli, ResumeWithoutCheckpointFails) {
  EXPECT_EQ(
      run("resume_missing", "train " + data() + " --method core --out " +
                                (root_ / "never.pt").string() + " --epochs 1 --resume" + small()),
      1);
  EXPECT_NE(log().find("no checkpoint to continue from"), std::string::npos) << log();
}

// Before: a folder as --out trained to the end, then failed copying the checkpoint.
TEST_F(TrainEvalCli, UnwritableOutFailsBeforeTraining) {
  fs::create_directories(root_ / "a_folder");
  EXPECT_EQ(run("out_folder", "train " + data() + " --method none --out " +
                                  (root_ / "a_folder").string() + " --epochs 1" + small()),
            2);
  EXPECT_NE(log().find("train --out: '" + (root_ / "a_folder").string() + "' is a folder"),
            std::string::npos)
      << log();
  EXPECT_EQ(log().find("training samples"), std::string::npos) << "it trained first: " << log();
  EXPECT_FALSE(fs::exists(root_ / "a_folder.train"));
  EXPECT_EQ(run("out_proc", "train " + data() +
                                " --method none --out /proc/self/model.pt --epochs 1" + small()),
            1);
  EXPECT_NE(log().find("/proc/self/model.pt: cannot be written"), std::string::npos) << log();
  EXPECT_EQ(log().find("training samples"), std::string::npos) << log();
}

TEST_F(TrainEvalCli, EvalLoadsTheCheckpointAndAppends) {
  train_once("core");
  const fs::path out = root_ / "eval_core", all = root_ / "all.json";
  ASSERT_EQ(
      run("eval_core", "eval " + data() + " --split test --method core --weights " +
                           (root_ / "core.pt").string() + " --out " + out.string() +
                           " --png-frames 0 --threads 1 --append-to " + all.string() + small()),
      0)
      << log();
  std::ifstream in(out / "eval.json");
  const json e = json::parse(in);
  EXPECT_EQ(e["method"], "core");
  EXPECT_EQ(e["frames"], 2);
  // One partner (CAV 1, 15 m away) sends one sparse message per frame.
  ASSERT_EQ(e["bytes_per_message"]["count"], 2);
  std::ifstream in_all(all);
  const json a = json::parse(in_all);
  ASSERT_TRUE(a.contains("core"));
  const json& c = a["core"];
  for (const char* k : {"ap50", "ap70", "iou_vehicle", "iou_road", "iou_lane", "kb_per_message"})
    EXPECT_TRUE(c.contains(k)) << k;
  EXPECT_NEAR(c["kb_per_message"].get<double>(),
              e["bytes_per_message"]["mean"].get<double>() / 1024.0, 1e-9);
  EXPECT_GT(c["kb_per_message"].get<double>(), 0.0);
  // A second method merges into the same file.
  ASSERT_EQ(run("eval_gt", "eval " + data() + " --split test --method gt --out " +
                               (root_ / "eval_gt").string() + " --append-to " + all.string()),
            0)
      << log();
  std::ifstream in_all2(all);
  const json a2 = json::parse(in_all2);
  EXPECT_TRUE(a2.contains("core"));
  EXPECT_EQ(a2["gt"]["ap50"], 1.0);
  EXPECT_EQ(a2["gt"]["kb_per_message"], 0.0);
}

TEST_F(TrainEvalCli, EvaluationsSideBySideAppendWithoutLosingEntries) {
  // Six `coopsim eval` processes at once into one file (a nightly job's pattern): the
  // read-modify-write is locked, so every key arrives.
  const fs::path all = root_ / "parallel.json";
  std::string cmd;
  for (int k = 0; k < 6; ++k) {
    const std::string key = "gt_" + std::to_string(k);
    cmd += std::string(COOPSIM_BINARY_DIR) + "/bin/coopsim eval " + data() +
           " --split test --method gt --out " + (root_ / key).string() + " --append-to " +
           all.string() + " --append-key " + key + " > " + (root_ / (key + ".txt")).string() +
           " 2>&1 & ";
  }
  ASSERT_EQ(std::system(("sh -c '" + cmd + "wait'").c_str()), 0);
  std::ifstream in(all);
  const json a = json::parse(in);
  for (int k = 0; k < 6; ++k) EXPECT_TRUE(a.contains("gt_" + std::to_string(k))) << a.dump();
}

TEST_F(TrainEvalCli, EvalRefusesCheckpointOfAnotherConfig) {
  train_once("core");
  // Default config (256 x 256 grid) against the small-grid checkpoint.
  EXPECT_EQ(run("eval_mismatch", "eval " + data() + " --split test --method core --weights " +
                                     (root_ / "core.pt").string() + " --out " +
                                     (root_ / "eval_mismatch").string()),
            1);
  EXPECT_NE(log().find("checkpoint does not fit the config"), std::string::npos) << log();
  EXPECT_NE(log().find("bev_rows"), std::string::npos) << log();
}

TEST_F(TrainEvalCli, BadMethodIsAUsageError) {
  EXPECT_EQ(
      run("bad_train", "train " + data() + " --method cooper --out " + (root_ / "x.pt").string()),
      2);
  EXPECT_NE(log().find("unknown method 'cooper'"), std::string::npos) << log();
  EXPECT_EQ(run("bad_eval", "eval " + data() + " --method cooper --weights x.pt"), 2);
  EXPECT_NE(log().find("unknown method 'cooper'"), std::string::npos) << log();
  EXPECT_EQ(run("no_weights", "eval " + data() + " --method core"), 2);
  EXPECT_NE(log().find("needs --weights"), std::string::npos) << log();
}

// The paper's other baselines through the CLI (issue 17): each trains and evaluates like
// the others; disconet needs its early teacher before any data is read; where2comm's
// threshold is an eval option that only it accepts and that changes its bytes.
TEST_F(TrainEvalCli, OtherBaselinesTrainAndEvaluate) {
  EXPECT_EQ(run("disconet_no_teacher", "train " + data() + " --method disconet --out " +
                                           (root_ / "d.pt").string() + " --epochs 1" + small()),
            2);
  EXPECT_NE(log().find("--distill-from"), std::string::npos) << log();
  EXPECT_EQ(log().find("training samples"), std::string::npos) << "it read the data: " << log();
  train_once("early");
  ASSERT_EQ(run("disconet", "train " + data() + " --method disconet --out " +
                                (root_ / "disconet.pt").string() +
                                " --epochs 1 --threads 1 "
                                "--quiet --distill-from " +
                                (root_ / "early.pt").string() + small()),
            0)
      << log();
  EXPECT_NE(log().find("distill from"), std::string::npos) << log();
  train_once("where2comm");
  std::vector<double> kb;
  for (const char* t : {"0", "0.5"}) {
    const std::string key = std::string("w2c_") + t;
    ASSERT_EQ(
        run("eval_" + key, "eval " + data() + " --split test --method where2comm --weights " +
                               (root_ / "where2comm.pt").string() + " --confidence-threshold " + t +
                               " --out " + (root_ / ("ev_" + key)).string() + " --append-to " +
                               (root_ / "w2c.json").string() + " --append-key " + key + small()),
        0)
        << log();
  }
  const json rows = json::parse(read(root_ / "w2c.json"));
  EXPECT_EQ(rows["w2c_0.5"]["settings"]["confidence_threshold"], 0.5);
  EXPECT_GT(rows["w2c_0"]["kb_per_message"].get<double>(),
            rows["w2c_0.5"]["kb_per_message"].get<double>());
  EXPECT_EQ(run("threshold_core", "eval " + data() +
                                      " --method core --weights x.pt "
                                      "--confidence-threshold 0.1" +
                                      small()),
            2);
  EXPECT_NE(log().find("applies to where2comm only"), std::string::npos) << log();
}
