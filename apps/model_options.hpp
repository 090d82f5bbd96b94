#pragma once
// Options shared by `coopsim train` and the model methods of `coopsim eval`: the
// core_model config (default or --config FILE), the method, threads, seed and the
// spatial ratio, resolved the same way on both sides so that a checkpoint trained with
// some options is loaded with the same network shape.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "coopsim/core_model/config.hpp"

namespace coopsim::cli {

struct ModelOptions {
  std::string config_path;  // empty: core_model's defaults
  std::string method;
  int threads = 2;
  std::uint64_t seed = 42;
  double ratio = 1.0;                  // K x R, in (0, 1]; only applied when given
  double confidence_threshold = 0.01;  // where2comm's; only applied when given
};

// Adds --config, --threads, --ratio, --confidence-threshold and, with with_seed, --seed (not
// --method: each command words it; eval's --seed belongs to gt-perturbed).
void add_model_options(CLI::App& sub, ModelOptions& o, bool with_seed);

bool is_model_method(const std::string& name);  // a name of common/method_names.hpp's table

// The resolved config; UsageError (exit 2) naming `command` for a bad method.
core_model::CoreConfig resolve_model_config(const ModelOptions& o, const CLI::App& sub,
                                            const std::string& command);

}  // namespace coopsim::cli
