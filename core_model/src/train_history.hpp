#pragma once
// What a checkpoint's "extra" JSON keeps of a training run (so --resume continues it
// exactly), and the loss.csv it writes. Plain C++, no torch.
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/core_model/trainer.hpp"

namespace coopsim::core_model {

struct TrainState {
  TrainResult result;                        // history, best epoch and loss
  std::int64_t step = 0;                     // optimizer steps done (the schedule's clock)
  std::vector<std::string> warm_parameters;  // the warm lr group (init_from's copies)
  bool adamw = false;                        // false: written by the old Adam trainer
};

std::string state_json(const TrainState& s);
// Reads state_json's text and the older history-only form (adamw false).
TrainState state_from_json(const std::string& text);

// One row per epoch: losses, each term's share of the training loss, lr, steps.
void write_loss_csv(const std::string& path, const std::vector<EpochRecord>& history);

}  // namespace coopsim::core_model
