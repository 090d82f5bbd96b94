#include "train_history.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "coopsim/common/error.hpp"

namespace coopsim::core_model {

std::string state_json(const TrainState& s) {
  const TrainResult& r = s.result;
  nlohmann::json j;
  j["best_epoch"] = r.best_epoch;
  j["best_val_loss"] = r.best_val_loss;
  j["history"] = nlohmann::json::array();
  // Positional rows, the first eight as the Adam trainer wrote them.
  for (const EpochRecord& e : r.history)
    j["history"].push_back({e.epoch, e.train_loss, e.val_loss, e.train_cls, e.train_reg,
                            e.train_seg, e.train_recon, e.samples_per_s, e.train_distill,
                            e.share_cls, e.share_reg, e.share_seg, e.share_recon, e.share_distill,
                            e.lr, e.steps});
  j["optimizer"] = "adamw";
  j["step"] = s.step;
  j["warm_parameters"] = s.warm_parameters;
  return j.dump();
}

TrainState state_from_json(const std::string& text) {
  TrainState s;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    TrainResult& r = s.result;
    r.best_epoch = j.at("best_epoch").get<int>();
    r.best_val_loss = j.at("best_val_loss").get<double>();
    for (const auto& e : j.at("history")) {
      EpochRecord x;
      x.epoch = e.at(0);
      x.train_loss = e.at(1);
      x.val_loss = e.at(2);
      x.train_cls = e.at(3);
      x.train_reg = e.at(4);
      x.train_seg = e.at(5);
      x.train_recon = e.at(6);
      x.samples_per_s = e.at(7);
      if (e.size() >= 16) {
        x.train_distill = e[8];
        x.share_cls = e[9], x.share_reg = e[10], x.share_seg = e[11];
        x.share_recon = e[12], x.share_distill = e[13];
        x.lr = e[14];
        x.steps = e[15];
      }
      r.history.push_back(x);
    }
    s.adamw = j.value("optimizer", "") == "adamw";
    s.step = j.value("step", std::int64_t{0});
    if (j.contains("warm_parameters"))
      s.warm_parameters = j["warm_parameters"].get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw Error("checkpoint training history", std::string("unreadable: ") + e.what());
  }
  return s;
}

void write_loss_csv(const std::string& path, const std::vector<EpochRecord>& h) {
  std::ofstream f(path);
  if (!f) throw Error(path, "cannot write loss curve");
  f << "epoch,train_loss,val_loss,train_cls,train_reg,train_seg,train_recon,samples_per_s,"
       "train_distill,share_cls,share_reg,share_seg,share_recon,share_distill,lr,steps\n";
  for (const EpochRecord& e : h)
    f << e.epoch << ',' << e.train_loss << ',' << e.val_loss << ',' << e.train_cls << ','
      << e.train_reg << ',' << e.train_seg << ',' << e.train_recon << ',' << e.samples_per_s << ','
      << e.train_distill << ',' << e.share_cls << ',' << e.share_reg << ',' << e.share_seg << ','
      << e.share_recon << ',' << e.share_distill << ',' << e.lr << ',' << e.steps << '\n';
}

}  // namespace coopsim::core_model
