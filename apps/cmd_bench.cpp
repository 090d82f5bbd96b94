// `coopsim bench MATRIX.yaml`: the nightly benchmark matrix (jobs/bench.hpp), and
// `coopsim bench merge OUT.sqlite IN.sqlite...`: the shard stores of a night joined.
// Exit 0 when every cell finished and nothing regressed, 1 on a regression or a failed
// cell (report.md / junit.xml say which), 2 on bad usage or a bad matrix file (the
// message names the file and the key).
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/jobs/bench.hpp"
#include "stop_signals.hpp"

namespace coopsim::cli {

namespace {

struct BenchArgs {
  jobs::BenchOptions options;
  std::string shard;
  int shards = 0;
  std::string merge_out;
  std::vector<std::string> merge_in;
  std::string merge_report;
  std::int64_t merge_baseline = 0;
  double merge_tolerance = 0.10;
};

void print_outcome(const jobs::BenchOutcome& r) {
  std::printf(
      "bench: night %lld, %d cells (%d run, %d skipped as finished, %d failed), %d checks, "
      "%d regressions against %s; report %s/report.md, junit %s/junit.xml\n",
      static_cast<long long>(r.night_id), r.cells, r.cells_run, r.cells_skipped, r.cells_failed,
      r.checks, r.regressions,
      r.baseline_id ? ("night " + std::to_string(r.baseline_id)).c_str() : "no baseline",
      r.out_dir.c_str(), r.out_dir.c_str());
  std::fflush(stdout);
}

void fail_on(const jobs::BenchOutcome& r) {
  if (r.regressions > 0 || r.cells_failed > 0)
    throw Error("bench", std::to_string(r.regressions) + " regression(s), " +
                             std::to_string(r.cells_failed) + " failed cell(s) in night " +
                             std::to_string(r.night_id) + " (see " + r.out_dir + "/report.md)");
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  auto* sub = app.add_subcommand("bench", torch_command_description("bench"));
  sub->add_option("matrix", a->options.matrix_path, "matrix file (bench/nightly.yaml)");
  sub->add_option("--store", a->options.store, "SQLite run store (bench_nights, bench_cells)")
      ->capture_default_str();
  sub->add_option("--out", a->options.out_dir,
                  "report.md, junit.xml, summary.json and the cells' folders "
                  "(default runs/bench/<matrix name>[/shardIofN])");
  sub->add_option("--jobs", a->options.jobs, "run cells at once (components run alone)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  sub->add_option("--shard", a->shard,
                  "I/N: this shard's cells (default: SLURM_ARRAY_TASK_ID of "
                  "SLURM_ARRAY_TASK_COUNT, or JOB_COMPLETION_INDEX of --shards)");
  sub->add_option("--shards", a->shards,
                  "shard count for a Kubernetes Indexed Job (JOB_COMPLETION_INDEX; default "
                  "COOPSIM_BENCH_SHARDS)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--baseline", a->options.baseline_night,
                  "compare with this night id (default: the previous done night of the matrix "
                  "on this machine fingerprint)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 53));
  sub->add_flag("--resume", a->options.require_resume,
                "insist on resuming (it is the default whenever an incomplete night of the "
                "matrix, commit, shard and machine exists): fail if there is none");
  sub->add_flag("--new-night", a->options.new_night, "never resume: start a new night");
  sub->add_flag("!--no-progress", a->options.progress, "no progress line");
  sub->get_option("--resume")->excludes(sub->get_option("--new-night"));

  auto* merge = sub->add_subcommand("merge",
                                    "Join shard stores into one (nights of one matrix, "
                                    "commit and shard count become one night)");
  merge->add_option("out", a->merge_out, "output store")->required();
  merge->add_option("in", a->merge_in, "shard stores")->required();
  merge->add_option("--out-report", a->merge_report,
                    "also write report.md, junit.xml, summary.json of the merged night(s) here");
  merge->add_option("--baseline", a->merge_baseline, "baseline night id for that report");
  merge->add_option("--tolerance", a->merge_tolerance, "timing tolerance of that report")
      ->capture_default_str();
  merge->callback([a] {
    const jobs::BenchMergeResult r = jobs::merge_bench_stores(a->merge_out, a->merge_in);
    std::printf("bench merge: %zu night(s), %d cell rows into %s\n", r.nights.size(),
                r.cells_copied, a->merge_out.c_str());
    if (a->merge_report.empty()) return;
    bool failed = false;
    for (const std::int64_t id : r.nights) {
      const std::string dir =
          r.nights.size() == 1 ? a->merge_report : a->merge_report + "/night" + std::to_string(id);
      jobs::BenchOutcome o =
          jobs::report_bench_night(a->merge_out, id, a->merge_baseline, dir, a->merge_tolerance);
      print_outcome(o);
      failed = failed || o.regressions > 0;
    }
    if (failed) throw Error("bench merge", "regressions flagged (see the reports)");
  });

  auto* show = sub->add_subcommand("show", "Print the store's bench nights and cells as JSON");
  show->add_option("--store", a->options.store, "SQLite run store")->capture_default_str();
  show->callback(
      [a] { std::printf("%s\n", jobs::bench_store_json(a->options.store).dump(2).c_str()); });

  sub->callback([a, sub] {
    if (sub->got_subcommand("merge") || sub->got_subcommand("show")) return;
    if (a->options.matrix_path.empty())
      throw UsageError("bench", "a matrix file is required (e.g. bench/nightly.yaml)");
    a->options.shard = jobs::shard_from_env(a->shard, a->shards);
    const StopSignals signals;
    const jobs::BenchOutcome r = jobs::run_bench(a->options, signals.flag());
    print_outcome(r);
    signals.throw_if_interrupted(r.interrupted);
    fail_on(r);
  });
}

}  // namespace coopsim::cli
