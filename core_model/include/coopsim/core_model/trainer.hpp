#pragma once
// Training as a library call (the CLI's `coopsim train` wraps it).
//
// Adam (lr from TrainConfig), one sample per step in a seeded shuffled order,
// validation every epoch, early stopping after `patience` epochs without a better
// validation loss. Writes, as it goes, to out_dir: loss.csv (one row per epoch),
// loss.png, last.pt (+ last.pt.optim) and best.pt. Deterministic for a seed and a
// thread count. resume_from continues from a last.pt (epoch count, best loss, Adam
// state). Errors (unreadable sample, bad checkpoint, unwritable dir) throw Error.
#include <string>
#include <vector>

#include "coopsim/core_model/model.hpp"
#include "coopsim/core_model/sample.hpp"

namespace coopsim::core_model {

struct EpochRecord {
  int epoch = 0;  // 1-based
  double train_loss = 0, val_loss = 0;
  double train_cls = 0, train_reg = 0, train_seg = 0, train_recon = 0;
  double samples_per_s = 0;
};

struct TrainResult {
  std::vector<EpochRecord> history;  // including epochs before a resume
  int best_epoch = 0;
  double best_val_loss = 0;
  bool stopped_early = false;
  std::string best_checkpoint;
};

TrainResult train(CoreModel& model, const SampleSource& train_set, const SampleSource& val_set,
                  const TrainConfig& config);

// Mean loss over a source in eval mode (no gradients).
double evaluate_loss(CoreModel& model, const SampleSource& set, double recon_weight);

// Loss curve as a PNG (train blue, validation red, log-scale y).
void write_loss_png(const std::string& path, const std::vector<EpochRecord>& history);

}  // namespace coopsim::core_model
