#pragma once
// Checkpoint files: torch::serialize archive of the network + a JSON string
// {format, format_version, shape, config, extra} under the key "coopsim_meta".
#include <string>
#include <vector>

#include "model_impl.hpp"

namespace coopsim::core_model {

constexpr int kCheckpointFormatVersion = 1;

void save_checkpoint(const CoreModel::Impl& m, const std::string& path,
                     const std::string& extra_json = "{}");
// Loads into m after checking format and shape; returns the "extra" JSON text.
std::string load_checkpoint(CoreModel::Impl& m, const std::string& path);
// Copies the tensors of another method's checkpoint that exist in m under the same name
// and shape (e.g. none's encoder and heads into core); returns how many were copied.
// copied_parameters (optional) receives the dotted names of the copied parameters
// (named_parameters(); buffers are copied but not listed): the trainer's warm group.
std::size_t init_from_checkpoint(CoreModel::Impl& m, const std::string& path,
                                 std::vector<std::string>* copied_parameters = nullptr);
// The method a checkpoint was trained as ("none", "early", ...), after the format check.
std::string checkpoint_method(const std::string& path);

}  // namespace coopsim::core_model
