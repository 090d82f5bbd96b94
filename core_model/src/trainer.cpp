#include "coopsim/core_model/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

#include "augment.hpp"
#include "checkpoint.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/progress.hpp"
#include "distill.hpp"
#include "losses.hpp"
#include "train_history.hpp"
#include "train_schedule.hpp"

namespace coopsim::core_model {

namespace {

// Sums of one epoch's loss terms, each as weighted in the loss.
struct TermSums {
  double total = 0, cls = 0, reg = 0, seg = 0, recon = 0, distill = 0;
  double recon_raw = 0, distill_raw = 0;
};

void finish_record(EpochRecord& rec, const TermSums& t, double n) {
  rec.train_loss = t.total / n;
  rec.train_cls = t.cls / n, rec.train_reg = t.reg / n, rec.train_seg = t.seg / n;
  rec.train_recon = t.recon_raw / n, rec.train_distill = t.distill_raw / n;
  const double sum = std::max(1e-30, t.cls + t.reg + t.seg + t.recon + t.distill);
  rec.share_cls = t.cls / sum, rec.share_reg = t.reg / sum, rec.share_seg = t.seg / sum;
  rec.share_recon = t.recon / sum, rec.share_distill = t.distill / sum;
}

// The state a run starts from: fresh (with init_from's warm group) or a last.pt.
TrainState start_state(CoreModel::Impl& m, const TrainConfig& cfg, std::size_t& init_tensors) {
  TrainState st;
  st.result.best_val_loss = INFINITY;
  if (!cfg.resume_from.empty()) {
    if (!cfg.init_from.empty())
      throw Error("train", "init_from cannot be combined with resume_from");
    st = state_from_json(load_checkpoint(m, cfg.resume_from));
    if (!st.adamw)
      throw Error(cfg.resume_from,
                  "written by the Adam trainer (no step counter or AdamW "
                  "state): start a new run, e.g. --init-from this file");
  } else if (!cfg.init_from.empty()) {
    init_tensors = init_from_checkpoint(m, cfg.init_from, &st.warm_parameters);
  }
  return st;
}

}  // namespace

double evaluate_loss(CoreModel& model, const SampleSource& set, double recon_weight) {
  CoreModel::Impl& m = model.impl();
  torch::NoGradGuard no_grad;
  m.net->eval();
  double sum = 0;
  for (size_t i = 0; i < set.size(); ++i)
    sum += forward_loss(m, prepare_sample(m, set.sample(i)), recon_weight).total.item<double>();
  return set.size() ? sum / set.size() : 0.0;
}

TrainResult train(CoreModel& model, const SampleSource& train_set, const SampleSource& val_set,
                  const TrainConfig& cfg) {
  if (train_set.size() == 0) throw Error("train", "empty training set");
  CoreModel::Impl& m = model.impl();
  std::error_code ec;
  std::filesystem::create_directories(cfg.out_dir, ec);
  if (ec) throw Error(cfg.out_dir, "cannot create output directory: " + ec.message());
  const std::string last = cfg.out_dir + "/last.pt", best = cfg.out_dir + "/best.pt";

  if (m.config.method == Method::kDiscoNet && cfg.distill_from.empty())
    throw Error("train --method disconet",
                "DiscoNet learns from an early-fusion teacher: pass --distill-from an `early` "
                "checkpoint (e.g. weights/early.pt)");
  // Before the seed: the teacher's construction seeds torch itself.
  std::unique_ptr<Distiller> teacher;
  if (!cfg.distill_from.empty())
    teacher = std::make_unique<Distiller>(m.config, cfg.distill_from, cfg.distill_occupied_only);
  torch::manual_seed(cfg.seed);
  std::size_t init_tensors = 0;
  TrainState st = start_state(m, cfg, init_tensors);
  TrainOptimizer optim(m.net, {st.warm_parameters.begin(), st.warm_parameters.end()}, cfg);
  if (!cfg.resume_from.empty()) optim.load(cfg.resume_from + ".optim");
  TrainResult& result = st.result;
  result.best_checkpoint = best;
  result.init_tensors = init_tensors;
  result.warm_parameters = optim.warm_count();
  if (!cfg.init_from.empty()) {
    std::printf("init from %s: %zu tensors copied, %zu parameters at lr x %g\n",
                cfg.init_from.c_str(), init_tensors, result.warm_parameters, cfg.warm_lr_scale);
    std::fflush(stdout);
  }
  int since_best = 0;
  for (const EpochRecord& e : result.history) since_best = e.epoch - result.best_epoch;
  const int first_epoch = static_cast<int>(result.history.size()) + 1;
  const std::int64_t total_steps =
      static_cast<std::int64_t>(cfg.epochs) * static_cast<std::int64_t>(train_set.size());

  std::vector<size_t> order(train_set.size());
  for (int epoch = first_epoch; epoch <= cfg.epochs; ++epoch) {
    // The order depends on (seed, epoch) only, so a resumed run repeats a straight one.
    std::iota(order.begin(), order.end(), 0);
    std::mt19937_64 rng(cfg.seed * 1000003ull + static_cast<std::uint64_t>(epoch));
    std::shuffle(order.begin(), order.end(), rng);
    torch::manual_seed(cfg.seed + static_cast<std::uint64_t>(epoch));  // message sampling
    m.net->train();
    EpochRecord rec;
    rec.epoch = epoch;
    TermSums sums;
    ProgressLine progress("epoch " + std::to_string(epoch) + "/" + std::to_string(cfg.epochs),
                          order.size(), "samples", cfg.progress ? 1.0 : 1e9);
    const auto t0 = std::chrono::steady_clock::now();
    for (size_t k = 0; k < order.size(); ++k) {
      TrainingSample sample = train_set.sample(order[k]);
      augment_sample(sample, draw_augmentation(cfg, epoch, order[k]), m.config.bev.grid);
      const LossTerms l = forward_loss(m, prepare_sample(m, sample), cfg.recon_weight);
      torch::Tensor total = l.total;
      if (teacher) {
        const torch::Tensor kd = distill_loss(l.fused, teacher->target(sample));
        total = total + cfg.distill_weight * kd;
        sums.distill_raw += kd.item<double>();
        sums.distill += cfg.distill_weight * kd.item<double>();
      }
      const double loss = total.item<double>();
      if (!std::isfinite(loss))
        throw Error("train: epoch " + std::to_string(epoch), "loss is not finite");
      rec.lr = optim.set_step(st.step, total_steps);
      optim.zero_grad();
      total.backward();
      optim.step();
      ++st.step;
      sums.total += loss;
      sums.cls += l.cls.item<double>();
      sums.reg += l.reg.item<double>();
      sums.seg += l.seg.item<double>();
      sums.recon_raw += l.recon.item<double>();
      sums.recon += cfg.recon_weight * l.recon.item<double>();
      if (cfg.progress) {
        std::ostringstream extra;
        extra << "loss " << sums.total / (k + 1) << " lr " << rec.lr;
        progress.update(k + 1, extra.str());
      }
    }
    const double n = static_cast<double>(order.size());
    finish_record(rec, sums, n);
    rec.steps = st.step;
    rec.samples_per_s =
        n / std::max(1e-9,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    rec.val_loss =
        val_set.size() ? evaluate_loss(model, val_set, cfg.recon_weight) : rec.train_loss;
    if (cfg.progress) {
      std::ostringstream extra;
      extra << "loss " << rec.train_loss << " val " << rec.val_loss << " lr " << rec.lr;
      progress.finish(extra.str());
    }
    result.history.push_back(rec);
    if (rec.val_loss < result.best_val_loss) {
      result.best_val_loss = rec.val_loss;
      result.best_epoch = epoch;
      since_best = 0;
      save_checkpoint(m, best, state_json(st));
    } else {
      ++since_best;
    }
    // The optimizer first: a last.pt never refers to a step its .optim has not reached.
    optim.save(last + ".optim");
    save_checkpoint(m, last, state_json(st));
    write_loss_csv(cfg.out_dir + "/loss.csv", result.history);
    write_loss_png(cfg.out_dir + "/loss.png", result.history);
    if (since_best >= cfg.patience) {
      result.stopped_early = true;
      break;
    }
  }
  m.net->eval();
  return result;
}

}  // namespace coopsim::core_model
