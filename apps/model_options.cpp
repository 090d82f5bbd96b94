#include "model_options.hpp"

#include "coopsim/common/error.hpp"
#include "coopsim/common/method_names.hpp"

namespace coopsim::cli {

void add_model_options(CLI::App& sub, ModelOptions& o, bool with_seed) {
  sub.add_option("--config", o.config_path, "core_model config yaml (default: built-in lite grid)");
  sub.add_option("--threads", o.threads, "Torch threads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  if (with_seed)
    sub.add_option("--seed", o.seed, "Random seed (init, sample order, message sampling)")
        ->capture_default_str();
  sub.add_option("--ratio", o.ratio, "Spatial ratio of message cells sent, K x R in (0, 1]")
      ->check(CLI::Range(1e-6, 1.0));
  sub.add_option("--confidence-threshold", o.confidence_threshold,
                 "where2comm: send the valid cells whose detection confidence is at least this "
                 "(default: the config's compression.confidence_threshold, 0.01)")
      ->check(CLI::Range(0.0, 1.0));
}

bool is_model_method(const std::string& name) {
  for (const std::string& m : core_model::method_names())
    if (name == m) return true;
  return false;
}

core_model::CoreConfig resolve_model_config(const ModelOptions& o, const CLI::App& sub,
                                            const std::string& command) {
  if (!is_model_method(o.method))
    throw UsageError(command + " --method",
                     "unknown method '" + o.method + "' (" + method_name_list(false) + ")");
  core_model::CoreConfig c = o.config_path.empty()
                                 ? core_model::CoreConfig{}
                                 : core_model::load_core_config_file(o.config_path);
  c.method = core_model::method_from_name(o.method);
  c.threads = o.threads;
  c.seed = o.seed;
  c.train.seed = o.seed;
  if (sub.count("--ratio")) c.set_spatial_ratio(o.ratio);
  if (sub.count("--confidence-threshold")) {
    if (c.method != core_model::Method::kWhere2comm)
      throw UsageError(
          command + " --confidence-threshold",
          "applies to where2comm only (method '" + o.method + "' selects cells by --ratio)");
    c.compression.confidence_threshold = o.confidence_threshold;
  }
  core_model::validate(c, command);
  return c;
}

}  // namespace coopsim::cli
