// `coopsim eval`: score a method offline on a dataset split; writes eval.json,
// frames.jsonl, pr_curves.json and BEV PNGs (see server/eval_runner.hpp).
// Model methods plug in here: construct their EvalMethod in make_method()
// (jobs/eval_model_method.hpp); --append-to merges the summary into a shared file.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/geometry.hpp"
#include "coopsim/common/method_names.hpp"
#include "coopsim/jobs/eval_model_method.hpp"
#include "coopsim/server/eval_gt_methods.hpp"
#include "coopsim/server/eval_robustness_plot.hpp"
#include "coopsim/server/eval_runner.hpp"
#include "coopsim/server/eval_sweep_plot.hpp"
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
  double ap_score_floor = 0.01;
  bool keep_own_boxes = false;
  std::string plot_robustness;
  std::string plot_sweep;
  std::string plot_methods;
  std::vector<std::string> plot_methods_sweeps;
  std::string plot_methods_set;
};

// "AP@0.7 0.493 [0.451, 0.532]": the point estimate with its bootstrap interval.
void print_ap(double threshold, const server::ApResult& ap, const server::Interval* ci) {
  if (!ap.defined) {
    std::printf(" AP@%g n/a", threshold);
    return;
  }
  std::printf(" AP@%g %.3f", threshold, ap.value);
  if (ci && ci->defined) std::printf(" [%.3f, %.3f]", ci->lo, ci->hi);
}

std::unique_ptr<server::EvalMethod> make_method(const EvalOptions& o, const CLI::App& sub) {
  const bool perturb_given = sub.count("--seed") + sub.count("--drop-fraction") +
                                 sub.count("--pos-sigma-m") + sub.count("--yaw-sigma-deg") +
                                 sub.count("--fp-per-frame") >
                             0;
  if (o.method == "gt" || o.method == "gt-perturbed") {
    if (sub.count("--ratio") + sub.count("--config") + sub.count("--confidence-threshold") > 0)
      throw UsageError("eval",
                       "--ratio, --confidence-threshold and --config are for model methods");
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
                     "unknown method '" + o.method + "' (" + method_name_list(true) + ")");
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
  mc.ap_score_floor = o.ap_score_floor;
  mc.drop_own_boxes = !o.keep_own_boxes;
  return std::make_unique<jobs::ModelEvalMethod>(mc);
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto opts = std::make_shared<EvalOptions>();
  auto* sub = app.add_subcommand("eval", torch_command_description("eval"));
  sub->add_option("--data", opts->config.data_dirs,
                  "Dataset folder (OPV2V layout); repeat to pool several (e.g. one per SUMO seed)");
  sub->add_option("--method", opts->method, "Method to score: " + method_name_list(true));
  sub->add_option("--plot-robustness", opts->plot_robustness,
                  "Instead of scoring: plot AP@0.7 vs pose noise and vs latency per method from "
                  "a sweep's --append-to file (scripts/robustness_sweep.sh) into --out");
  sub->add_option("--plot-sweep", opts->plot_sweep,
                  "Instead of scoring: plot AP against KB per message from a message sweep's "
                  "--append-to file (scripts/protocol_eval.sh) into --out/ap_vs_kb.png");
  sub->add_option("--plot-methods", opts->plot_methods,
                  "Instead of scoring: plot every method's AP@0.7 against KB per message from "
                  "an --append-to file (weights/eval.json) into --out/ap70_vs_kb_methods.svg");
  sub->add_option(
      "--with-sweep", opts->plot_methods_sweeps,
      "--plot-methods: a sweep's --append-to file drawn as that method's curve "
      "(repeatable: weights/eval_ratio_sweep.json, weights/eval_where2comm_sweep.json)");
  sub->add_option("--rows", opts->plot_methods_set,
                  "--plot-methods: the rows whose key ends in this (default: the trained "
                  "scenarios' rows, without '@'; e.g. @osm_town)");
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
                  "by-partners buckets keep the scene's partner rule: --comm-range, 4 nearest)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  sub->add_option("--comm-range", opts->config.partner_range_m,
                  "Partners (and the ego's scene) within this range, m")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  sub->add_option("--max-frames", opts->config.max_frames,
                  "Score an evenly strided subset of this many frames (0: all)");
  sub->add_option("--bootstrap", opts->config.bootstrap_replicates,
                  "Bootstrap replicates over time steps for the 95% intervals (0: none)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  sub->add_option("--bootstrap-seed", opts->config.bootstrap_seed, "Seed of the bootstrap")
      ->capture_default_str();
  sub->add_option("--ap-score-floor", opts->ap_score_floor,
                  "Model methods decode down to this score for the AP curve (precision and "
                  "recall are also reported at detection.score_threshold)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub->add_flag("--keep-own-boxes", opts->keep_own_boxes,
                "Model methods: keep boxes on the ego's own body (partners see the ego; the GT "
                "excludes it, so each such box is a false positive; default: dropped)");
  sub->add_option("--pose-noise-m", opts->config.perturbation.pose_noise_m,
                  "Gaussian noise sigma on each partner's x and y as handed to the method, m")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  sub->add_option("--pose-noise-deg", opts->config.perturbation.pose_noise_deg,
                  "Gaussian noise sigma on each partner's heading as handed to the method, deg")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
  sub->add_option("--pose-noise-seed", opts->config.perturbation.noise_seed,
                  "Seed of the pose noise (one draw per scenario, frame and partner)")
      ->capture_default_str();
  sub->add_option("--latency-steps", opts->config.perturbation.latency_steps,
                  "Hand the method each partner's cloud and pose from frame f-K (100 ms steps; "
                  "needs a dataset from gen-data --every 1)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  sub->add_option("--skip-first-steps", opts->config.perturbation.skip_first_steps,
                  "Skip the ego-frames within this many steps of the recording's start (a "
                  "latency sweep gives its largest K, so every K scores the same frames)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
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
    if (o.plot_methods.empty() && (!o.plot_methods_sweeps.empty() || !o.plot_methods_set.empty()))
      throw UsageError("eval --with-sweep / --rows", "only go with --plot-methods FILE");
    if (!o.plot_methods.empty()) {
      std::printf("-> %s\n", server::write_methods_bytes_plot(o.plot_methods, o.plot_methods_sweeps,
                                                              o.config.out_dir, o.plot_methods_set)
                                 .c_str());
      return;
    }
    if (!o.plot_sweep.empty()) {
      std::printf("-> %s\n", server::write_sweep_plot(o.plot_sweep, o.config.out_dir).c_str());
      return;
    }
    if (!o.plot_robustness.empty()) {
      for (const auto& png : server::write_robustness_plots(o.plot_robustness, o.config.out_dir))
        std::printf("-> %s\n", png.c_str());
      return;
    }
    if (o.config.data_dirs.empty()) throw UsageError("eval --data", "is required");
    if (o.method.empty()) throw UsageError("eval --method", "is required");
    o.config.egos = o.egos == "all" ? server::EgoRule::kAll : server::EgoRule::kFirst;
    o.config.sorting = o.per_frame ? server::ApSorting::kPerFrame : server::ApSorting::kGlobal;
    o.config.area = o.eval_radius_m > 0.0 ? server::EvalArea::disc(o.eval_radius_m)
                                          : server::EvalArea::square(o.eval_range_m);
    if (sub->count("--eval-radius-m") && sub->count("--eval-range-m"))
      throw UsageError("eval", "give --eval-range-m or --eval-radius-m, not both");
    if (sub->count("--ap-score-floor") && !is_model_method(o.method))
      throw UsageError("eval --ap-score-floor", "is for model methods");
    auto method = make_method(o, *sub);
    if (const auto* m = dynamic_cast<const jobs::ModelEvalMethod*>(method.get()))
      o.config.operating_score = m->operating_score_threshold();
    const server::EvalSummary s = server::run_eval(o.config, *method);
    const auto& th = o.config.thresholds;
    std::printf("%s on %zu frames:", method->name().c_str(), s.frames);
    for (std::size_t t = 0; t < s.ap.size(); ++t)
      print_ap(th[t], s.ap[t], s.ci ? &s.ci->ap[t] : nullptr);
    for (std::size_t c = 0; c < server::kNumSegClasses; ++c) {
      const auto& r = s.seg[c];
      std::printf(" IoU(%s) ", seg_class_name(kScoredSegClasses[c]));
      if (!r.defined) {
        std::printf("n/a");
        continue;
      }
      std::printf("%.3f", r.iou);
      if (s.ci && s.ci->seg[c].defined)
        std::printf(" [%.3f, %.3f]", s.ci->seg[c].lo, s.ci->seg[c].hi);
    }
    for (const auto& [bucket, b] : s.by_partners) {
      std::printf("\n  partners %s (%zu frames):", bucket.c_str(), b.frames);
      for (std::size_t t = 0; t < b.ap.size(); ++t)
        print_ap(th[t], b.ap[t], s.ci ? &s.ci->bucket.at(bucket)[t] : nullptr);
    }
    if (!s.operating.empty()) {
      std::printf("\n  at score >= %g:", *o.config.operating_score);
      for (std::size_t t = 0; t < s.operating.size(); ++t)
        std::printf(" P/R@%g %.3f/%.3f", th[t], s.operating[t].precision, s.operating[t].recall);
    }
    if (s.ci)
      std::printf("\n  [95%% bootstrap over %zu time steps, %zu replicates]", s.ci->time_steps,
                  s.ci->replicates);
    if (s.frames_skipped_latency + s.partners_unheard_latency > 0)
      std::printf(
          "\n  latency: %zu ego-frames skipped (delayed step before the recording), %zu "
          "partner inputs not heard (delayed frame missing)",
          s.frames_skipped_latency, s.partners_unheard_latency);
    std::printf("\n-> %s\n", s.eval_json_path.c_str());
    if (!o.append_to.empty()) {
      AppendInfo info{o.append_key.empty() ? method->name() : o.append_key,
                      method->name(),
                      method->settings_json(),
                      o.config.data_dirs,
                      o.config.split,
                      s.eval_json_path,
                      o.config.perturbation};
      append_eval_summary(o.append_to, s, o.config.thresholds, info);
      std::printf("-> %s [%s]\n", o.append_to.c_str(), info.key.c_str());
    }
  });
}

}  // namespace coopsim::cli
