// `coopsim eval`: score a method offline on a dataset split; writes eval.json,
// frames.jsonl, pr_curves.json and BEV PNGs (see server/eval_runner.hpp).
// Model methods plug in here: construct their EvalMethod in make_method()
// (jobs/eval_model_method.hpp); --append-to merges the summary into a shared file.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/geometry.hpp"
#include "coopsim/jobs/eval_model_method.hpp"
#include "coopsim/server/eval_gt_methods.hpp"
#include "coopsim/server/eval_runner.hpp"
#include "eval_append.hpp"
#include "model_options.hpp"

namespace coopsim::cli {

namespace {

struct EvalOptions {
  server::EvalConfig config;
  std::string method, weights, append_to, append_key;
  std::string egos = "first";
  int max_partners = PartnerRule::kDefaultMaxPartners;
  ModelOptions model;
  bool per_frame = false;
  double eval_range_m = 51.2, eval_radius_m = 0.0;
  server::PerturbConfig perturb;
  double yaw_sigma_deg = 0.0;
};

std::unique_ptr<server::EvalMethod> make_method(const EvalOptions& o, const CLI::App& sub) {
  const bool perturb_given = sub.count("--seed") + sub.count("--drop-fraction") +
                                 sub.count("--pos-sigma-m") + sub.count("--yaw-sigma-deg") +
                                 sub.count("--fp-per-frame") >
                             0;
  if (o.method == "gt" || o.method == "gt-perturbed") {
    if (sub.count("--ratio") + sub.count("--config") > 0)
      throw UsageError("eval", "--ratio and --config are for model methods");
    if (!o.weights.empty())
      throw UsageError("eval --weights", "method " + o.method + " takes no weights");
    if (o.method == "gt") {
      if (perturb_given)
        throw UsageError("eval", "perturbation options need --method gt-perturbed");
      return std::make_unique<server::GtMethod>();
    }
    server::PerturbConfig p = o.perturb;
    p.yaw_sigma_rad = deg_to_rad(o.yaw_sigma_deg);
    return std::make_unique<server::GtPerturbedMethod>(p);
  }
  if (!is_model_method(o.method))
    throw UsageError("eval --method",
                     "unknown method '" + o.method +
                         "' (gt, gt-perturbed, none, early, late, fcooper, core, core_norecon)");
  if (perturb_given) throw UsageError("eval", "perturbation options need --method gt-perturbed");
  if (o.weights.empty())
    throw UsageError("eval --weights", "method " + o.method + " needs --weights FILE");
  ModelOptions mo = o.model;
  mo.method = o.method;
  jobs::ModelMethodConfig mc;
  mc.model = resolve_model_config(mo, sub, "eval");
  mc.weights = o.weights;
  mc.max_partners = o.max_partners;
  mc.comm_range_m = o.config.partner_range_m;
  return std::make_unique<jobs::ModelEvalMethod>(mc);
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto opts = std::make_shared<EvalOptions>();
  auto* sub = app.add_subcommand("eval", torch_command_description("eval"));
  sub->add_option("--data", opts->config.data_dir, "Dataset folder (OPV2V layout)")->required();
  sub->add_option(
         "--method", opts->method,
         "Method to score: gt, gt-perturbed, none, early, late, fcooper, core, core_norecon")
      ->required();
  sub->add_option("--weights", opts->weights, "Model weights (model methods only)");
  add_model_options(*sub, opts->model, false);
  sub->add_option(
      "--append-to", opts->append_to,
      "Also merge this method's summary into a shared JSON file (e.g. weights/eval.json)");
  sub->add_option("--append-key", opts->append_key,
                  "Object name in --append-to (default: the method name)");
  sub->add_option("--split", opts->config.split, "Split to score")->capture_default_str();
  sub->add_option("--out", opts->config.out_dir, "Output folder")->capture_default_str();
  sub->add_option("--eval-range-m", opts->eval_range_m,
                  "Evaluation area: |x| and |y| <= this (ego frame)")
      ->check(CLI::Range(0.1, 10000.0))
      ->capture_default_str();
  sub->add_option("--eval-radius-m", opts->eval_radius_m,
                  "Evaluation area: a disc of this radius instead of the square")
      ->check(CLI::Range(0.1, 10000.0));
  sub->add_flag("--ap-per-frame", opts->per_frame,
                "Report AP per frame then averaged (default: sorted globally)");
  sub->add_option("--png-frames", opts->config.png_frames, "BEV PNGs of the first N frames")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  sub->add_option("--egos", opts->egos,
                  "Evaluating CAVs: first (OpenCOOD's rule) or all (every CAV in turn)")
      ->check(CLI::IsMember({"first", "all"}))
      ->capture_default_str();
  sub->add_option("--max-partners", opts->max_partners,
                  "Partners a model method fuses at most (0: each CAV alone; the GT and the "
                  "by-partners buckets keep the scene's 7 nearest)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  sub->add_option("--comm-range", opts->config.partner_range_m,
                  "Partners (and the ego's scene) within this range, m")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  sub->add_option("--max-frames", opts->config.max_frames,
                  "Score an evenly strided subset of this many frames (0: all)");
  sub->add_option("--seed", opts->perturb.seed, "gt-perturbed: random seed");
  sub->add_option("--drop-fraction", opts->perturb.drop_fraction,
                  "gt-perturbed: fraction of visible GT boxes dropped per frame")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--pos-sigma-m", opts->perturb.position_sigma_m,
                  "gt-perturbed: position noise sigma (m)")
      ->check(CLI::Range(0.0, 100.0));
  sub->add_option("--yaw-sigma-deg", opts->yaw_sigma_deg, "gt-perturbed: yaw noise sigma (deg)")
      ->check(CLI::Range(0.0, 180.0));
  sub->add_option("--fp-per-frame", opts->perturb.false_positives_per_frame,
                  "gt-perturbed: false positives added per frame")
      ->check(CLI::Range(0, 1000));
  sub->callback([opts, sub] {
    EvalOptions& o = *opts;
    o.config.egos = o.egos == "all" ? server::EgoRule::kAll : server::EgoRule::kFirst;
    o.config.sorting = o.per_frame ? server::ApSorting::kPerFrame : server::ApSorting::kGlobal;
    o.config.area = o.eval_radius_m > 0.0 ? server::EvalArea::disc(o.eval_radius_m)
                                          : server::EvalArea::square(o.eval_range_m);
    if (sub->count("--eval-radius-m") && sub->count("--eval-range-m"))
      throw UsageError("eval", "give --eval-range-m or --eval-radius-m, not both");
    auto method = make_method(o, *sub);
    const server::EvalSummary s = server::run_eval(o.config, *method);
    std::printf("%s on %zu frames:", method->name().c_str(), s.frames);
    for (std::size_t t = 0; t < s.ap.size(); ++t) {
      if (s.ap[t].defined)
        std::printf(" AP@%g %.4f", o.config.thresholds[t], s.ap[t].value);
      else
        std::printf(" AP@%g n/a", o.config.thresholds[t]);
    }
    for (std::size_t c = 0; c < server::kNumSegClasses; ++c) {
      const auto& r = s.seg[c];
      const char* name = seg_class_name(kScoredSegClasses[c]);
      if (r.defined)
        std::printf(" IoU(%s) %.4f", name, r.iou);
      else
        std::printf(" IoU(%s) n/a", name);
    }
    std::printf("\n-> %s\n", s.eval_json_path.c_str());
    if (!o.append_to.empty()) {
      AppendInfo info{o.append_key.empty() ? method->name() : o.append_key, method->settings_json(),
                      o.config.data_dir, o.config.split, s.eval_json_path};
      append_eval_summary(o.append_to, s, o.config.thresholds, info);
      std::printf("-> %s [%s]\n", o.append_to.c_str(), info.key.c_str());
    }
  });
}

}  // namespace coopsim::cli
