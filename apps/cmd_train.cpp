// `coopsim train`: core_model's trainer on a dataset in the OPV2V layout.
//
// FILE (--out) receives the best checkpoint (lowest validation loss); next to it go
// FILE-stem.loss.csv and FILE-stem.loss.png. The trainer's own folder FILE.train/
// keeps last.pt (+ AdamW state) and best.pt while it runs; --resume continues from
// FILE.train/last.pt (its epoch count, step, best loss and AdamW state). Training
// samples come from --data's --split, validation samples from --val-data's (default:
// --data's) --val-split; best.pt and early stopping follow the validation loss.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/core_model/dataset_source.hpp"
#include "coopsim/core_model/model.hpp"
#include "coopsim/core_model/trainer.hpp"
#include "model_options.hpp"

namespace coopsim::cli {

namespace fs = std::filesystem;

namespace {

struct TrainOptions {
  ModelOptions model;
  std::vector<std::string> data, val_data;
  std::string out, split = "train", val_split = "val", init_from, distill_from;
  double distill_weight = -1;  // < 0: the config's train.distill_weight
  bool no_augment = false;
  int epochs = 20, patience = 3;
  bool resume = false, quiet = false;
  std::size_t max_samples = 0, max_val_samples = 0;
  int max_partners = PartnerRule::kDefaultMaxPartners;  // common/partners.hpp
  double comm_range_m = PartnerRule::kDefaultRangeM;
};

void copy_into_place(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) throw Error(to.string(), "cannot copy " + from.string() + ": " + ec.message());
}

void run_train(const TrainOptions& o, const CLI::App& sub) {
  core_model::CoreConfig cfg = resolve_model_config(o.model, sub, "train");
  const fs::path out(o.out);
  if (out.filename().empty())
    throw UsageError("train --out", "needs a file name, got '" + o.out + "'");
  // Checked before hours of training, not when the checkpoint is copied at the end.
  const fs::path stem = out.parent_path() / out.stem();
  check_output_file(o.out, "train --out");
  check_output_file(stem.string() + ".loss.csv", "train --out");
  check_output_file(stem.string() + ".loss.png", "train --out");
  const fs::path work = fs::path(o.out + ".train");
  if (fs::exists(work) && !fs::is_directory(work))
    throw Error(work.string(), "is a file; the trainer keeps its checkpoints in this folder");
  cfg.train.epochs = o.epochs;
  cfg.train.patience = o.patience;
  cfg.train.out_dir = work.string();
  cfg.train.progress = !o.quiet;
  if (!o.init_from.empty()) {
    if (o.resume) throw UsageError("train --init-from", "cannot be combined with --resume");
    cfg.train.init_from = o.init_from;
  }
  if (!o.distill_from.empty()) cfg.train.distill_from = o.distill_from;
  if (o.distill_weight >= 0) cfg.train.distill_weight = o.distill_weight;
  // Before any data is read: DiscoNet is defined by its teacher (core_model checks again).
  if (cfg.method == core_model::Method::kDiscoNet && cfg.train.distill_from.empty())
    throw UsageError("train --method disconet",
                     "DiscoNet learns from an early-fusion teacher: pass --distill-from an "
                     "`early` checkpoint (e.g. weights/early.pt)");
  if (o.no_augment) cfg.train.augment = false;
  if (o.resume) {
    const fs::path last = work / "last.pt";
    if (!fs::is_regular_file(last))
      throw Error(last.string(), "--resume: no checkpoint to continue from");
    cfg.train.resume_from = last.string();
  }

  core_model::DatasetSourceConfig train_src;
  train_src.roots = o.data;
  train_src.split = o.split;
  train_src.max_samples = o.max_samples;
  train_src.max_partners = o.max_partners;
  train_src.comm_range_m = o.comm_range_m;
  core_model::DatasetSourceConfig val_src = train_src;
  if (!o.val_data.empty()) val_src.roots = o.val_data;
  val_src.split = o.val_split;
  val_src.max_samples = o.max_val_samples;
  const core_model::DatasetSampleSource train_set(train_src, cfg.bev.grid);
  const core_model::DatasetSampleSource val_set(val_src, cfg.bev.grid);
  std::printf("train %s: %zu training samples (%s), %zu validation samples (%s)\n",
              core_model::method_name(cfg.method).c_str(), train_set.size(), o.split.c_str(),
              val_set.size(), o.val_split.c_str());
  std::fflush(stdout);

  std::printf(
      "AdamW lr %g (warm x %g), weight decay %g, warm-up %d steps, cosine to x %g; "
      "augment %s; recon weight %g%s\n",
      cfg.train.learning_rate, cfg.train.warm_lr_scale, cfg.train.weight_decay,
      cfg.train.warmup_steps, cfg.train.min_lr_ratio, cfg.train.augment ? "on" : "off",
      cfg.train.recon_weight,
      cfg.train.distill_from.empty() ? ""
                                     : ("; distill from " + cfg.train.distill_from + " x " +
                                        std::to_string(cfg.train.distill_weight))
                                           .c_str());
  std::fflush(stdout);

  core_model::CoreModel model(cfg);
  core_model::validate(cfg, "train");
  const core_model::TrainResult r = core_model::train(model, train_set, val_set, cfg.train);

  if (!out.parent_path().empty()) fs::create_directories(out.parent_path());
  copy_into_place(r.best_checkpoint, out);
  copy_into_place(work / "loss.csv", stem.string() + ".loss.csv");
  copy_into_place(work / "loss.png", stem.string() + ".loss.png");
  const auto& last = r.history.back();
  std::printf(
      "epochs %zu%s, best epoch %d val loss %.5f (last: train %.5f val %.5f, %.2f samples/s)\n",
      r.history.size(), r.stopped_early ? " (stopped early)" : "", r.best_epoch, r.best_val_loss,
      last.train_loss, last.val_loss, last.samples_per_s);
  std::printf("-> %s\n", out.string().c_str());
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto opts = std::make_shared<TrainOptions>();
  auto* sub = app.add_subcommand("train", torch_command_description("train"));
  sub->add_option("--data", opts->data, "Dataset folder(s); repeat to train on several")
      ->required();
  sub->add_option("--method", opts->model.method,
                  "none, early, late (trains the single-agent model), fcooper, core, core_norecon")
      ->required();
  sub->add_option("--out", opts->out, "Checkpoint file to write (best validation loss)")
      ->required();
  sub->add_option("--epochs", opts->epochs, "Epochs at most")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--patience", opts->patience, "Early stopping: epochs without improvement")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--split", opts->split, "Training split")->capture_default_str();
  sub->add_option("--val-split", opts->val_split, "Validation split")->capture_default_str();
  sub->add_option("--val-data", opts->val_data,
                  "Validation dataset folder(s) (e.g. another SUMO seed); repeat for several "
                  "(default: the --data folders)");
  sub->add_option("--max-samples", opts->max_samples,
                  "Train on an evenly strided subset of this many samples (0: all)");
  sub->add_option("--max-val-samples", opts->max_val_samples,
                  "Validate on an evenly strided subset of this many samples (0: all)");
  sub->add_option("--max-partners", opts->max_partners,
                  "Partners per training sample at most, nearest first (each costs an encode)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  sub->add_option("--comm-range", opts->comm_range_m, "Partners within this range, m")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  sub->add_option("--init-from", opts->init_from,
                  "Warm start: copy the tensors of another method's checkpoint that fit "
                  "(e.g. none.pt's encoder and heads into core)");
  sub->add_option("--distill-from", opts->distill_from,
                  "Distillation teacher: an early checkpoint (DiscoNet); the fused features "
                  "regress its features on the holistic cloud");
  sub->add_option("--distill-weight", opts->distill_weight,
                  "Weight of the distillation term (default: train.distill_weight, 1)")
      ->check(CLI::Range(0.0, 1e6));
  sub->add_flag("--no-augment", opts->no_augment,
                "No flip / rotation / scaling of training samples (train.augment: false)");
  sub->add_flag("--resume", opts->resume, "Continue from OUT.train/last.pt");
  sub->add_flag("--quiet", opts->quiet, "No progress line");
  add_model_options(*sub, opts->model, true);
  sub->callback([opts, sub] { run_train(*opts, *sub); });
}

}  // namespace coopsim::cli
