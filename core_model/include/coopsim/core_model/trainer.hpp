#pragma once
// Training as a library call (the CLI's `coopsim train` wraps it).
//
// AdamW (weight decay on conv weights only), one sample per step in a seeded shuffled
// order, lr warm-up then cosine decay over epochs x samples (TrainConfig), parameters
// copied by init_from at warm_lr_scale x lr. Training samples are augmented (flip,
// rotation, scale; the same for every agent of a sample, drawn from seed, epoch and
// sample index), validation samples never. With distill_from, the loss adds
// distill_weight x the distillation term towards an early teacher (distill.hpp).
// Validation every epoch (the task loss: no augmentation, no distillation), early
// stopping after `patience` epochs without a better validation loss. Writes, as it
// goes, to out_dir: loss.csv (one row per epoch: losses, each term's share of the
// training loss, lr, step), loss.png, last.pt (+ last.pt.optim) and best.pt.
// Deterministic for a seed and a thread count. resume_from continues from a last.pt
// (epoch count, step, best loss, warm group, AdamW state): a run interrupted after
// any epoch and resumed with the same config equals the straight run. Resuming with
// more epochs stretches the cosine over the new total. Errors (unreadable sample, bad
// checkpoint, unwritable dir, non-early teacher) throw Error.
#include <string>
#include <vector>

#include "coopsim/core_model/model.hpp"
#include "coopsim/core_model/sample.hpp"

namespace coopsim::core_model {

struct EpochRecord {
  int epoch = 0;  // 1-based
  double train_loss = 0, val_loss = 0;
  double train_cls = 0, train_reg = 0, train_seg = 0, train_recon = 0;  // unweighted
  double samples_per_s = 0;
  double train_distill = 0;  // unweighted, 0 without distill_from
  // Shares of train_loss of each term as weighted in the loss (sum 1).
  double share_cls = 0, share_reg = 0, share_seg = 0, share_recon = 0, share_distill = 0;
  double lr = 0;        // full lr of the epoch's last step
  long long steps = 0;  // optimizer steps done at the end of the epoch (all epochs)
};

struct TrainResult {
  std::vector<EpochRecord> history;  // including epochs before a resume
  int best_epoch = 0;
  double best_val_loss = 0;
  bool stopped_early = false;
  std::string best_checkpoint;
  std::size_t init_tensors = 0;     // tensors copied by init_from (buffers included)
  std::size_t warm_parameters = 0;  // parameters in the warm lr group
};

TrainResult train(CoreModel& model, const SampleSource& train_set, const SampleSource& val_set,
                  const TrainConfig& config);

// Mean loss over a source in eval mode (no gradients).
double evaluate_loss(CoreModel& model, const SampleSource& set, double recon_weight);

// Loss curve as a PNG (train blue, validation red, log-scale y).
void write_loss_png(const std::string& path, const std::vector<EpochRecord>& history);

}  // namespace coopsim::core_model
