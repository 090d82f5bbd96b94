#include "coopsim/core_model/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <sstream>

#include "checkpoint.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/progress.hpp"
#include "losses.hpp"

namespace coopsim::core_model {

namespace {

std::string history_json(const TrainResult& r) {
  nlohmann::json j;
  j["best_epoch"] = r.best_epoch;
  j["best_val_loss"] = r.best_val_loss;
  j["history"] = nlohmann::json::array();
  for (const EpochRecord& e : r.history)
    j["history"].push_back({e.epoch, e.train_loss, e.val_loss, e.train_cls, e.train_reg,
                            e.train_seg, e.train_recon, e.samples_per_s});
  return j.dump();
}

TrainResult history_from_json(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text);
  TrainResult r;
  r.best_epoch = j.at("best_epoch").get<int>();
  r.best_val_loss = j.at("best_val_loss").get<double>();
  for (const auto& e : j.at("history")) {
    EpochRecord x;
    x.epoch = e[0];
    x.train_loss = e[1];
    x.val_loss = e[2];
    x.train_cls = e[3];
    x.train_reg = e[4];
    x.train_seg = e[5];
    x.train_recon = e[6];
    x.samples_per_s = e[7];
    r.history.push_back(x);
  }
  return r;
}

void write_csv(const std::string& path, const std::vector<EpochRecord>& h) {
  std::ofstream f(path);
  if (!f) throw Error(path, "cannot write loss curve");
  f << "epoch,train_loss,val_loss,train_cls,train_reg,train_seg,train_recon,samples_per_s\n";
  for (const EpochRecord& e : h)
    f << e.epoch << ',' << e.train_loss << ',' << e.val_loss << ',' << e.train_cls << ','
      << e.train_reg << ',' << e.train_seg << ',' << e.train_recon << ',' << e.samples_per_s
      << '\n';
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

  torch::manual_seed(cfg.seed);
  torch::optim::Adam adam(m.net->parameters(), torch::optim::AdamOptions(cfg.learning_rate));
  TrainResult result;
  result.best_val_loss = INFINITY;
  if (!cfg.resume_from.empty()) {
    result = history_from_json(load_checkpoint(m, cfg.resume_from));
    const std::string optim = cfg.resume_from + ".optim";
    if (!std::filesystem::exists(optim)) throw Error(optim, "optimizer state for resume not found");
    try {
      torch::load(adam, optim);
    } catch (const c10::Error& e) {
      throw Error(optim, std::string("cannot read optimizer state: ") + e.what_without_backtrace());
    }
  }
  result.best_checkpoint = best;
  int since_best = 0;
  for (const EpochRecord& e : result.history) since_best = e.epoch - result.best_epoch;
  const int first_epoch = static_cast<int>(result.history.size()) + 1;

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
    ProgressLine progress("epoch " + std::to_string(epoch) + "/" + std::to_string(cfg.epochs),
                          order.size(), "samples", cfg.progress ? 1.0 : 1e9);
    const auto t0 = std::chrono::steady_clock::now();
    for (size_t k = 0; k < order.size(); ++k) {
      const PreparedSample s = prepare_sample(m, train_set.sample(order[k]));
      const LossTerms l = forward_loss(m, s, cfg.recon_weight);
      if (!std::isfinite(l.total.item<double>()))
        throw Error("train: epoch " + std::to_string(epoch), "loss is not finite");
      adam.zero_grad();
      l.total.backward();
      adam.step();
      rec.train_loss += l.total.item<double>();
      rec.train_cls += l.cls.item<double>();
      rec.train_reg += l.reg.item<double>();
      rec.train_seg += l.seg.item<double>();
      rec.train_recon += l.recon.item<double>();
      std::ostringstream extra;
      extra << "loss " << rec.train_loss / (k + 1);
      if (cfg.progress) progress.update(k + 1, extra.str());
    }
    const double n = static_cast<double>(order.size());
    rec.train_loss /= n, rec.train_cls /= n, rec.train_reg /= n, rec.train_seg /= n,
        rec.train_recon /= n;
    rec.samples_per_s =
        n / std::max(1e-9,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    rec.val_loss =
        val_set.size() ? evaluate_loss(model, val_set, cfg.recon_weight) : rec.train_loss;
    if (cfg.progress) {
      std::ostringstream extra;
      extra << "loss " << rec.train_loss << " val " << rec.val_loss;
      progress.finish(extra.str());
    }
    result.history.push_back(rec);
    if (rec.val_loss < result.best_val_loss) {
      result.best_val_loss = rec.val_loss;
      result.best_epoch = epoch;
      since_best = 0;
      save_checkpoint(m, best, history_json(result));
    } else {
      ++since_best;
    }
    save_checkpoint(m, last, history_json(result));
    torch::save(adam, last + ".optim");
    write_csv(cfg.out_dir + "/loss.csv", result.history);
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
