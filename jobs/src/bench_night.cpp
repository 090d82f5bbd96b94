// A night of `coopsim bench`: the matrix's cells (this shard's), the finished ones of
// the latest incomplete night of the same matrix, commit, machine and shard skipped
// (resume), the timed cells first and one at a time (components and runs with timing
// checks: nothing beside a timing), then the other run cells up to --jobs at once; every finished
// cell stored in its own transaction, then the report against the baseline.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>

#include "bench_internal.hpp"
#include "coopsim/common/atomic_file.hpp"
#include "coopsim/common/build_info.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/common/progress.hpp"
#include "coopsim/common/utc_time.hpp"
#include "coopsim/server/bench_history.hpp"

namespace fs = std::filesystem;

namespace coopsim::jobs {

using namespace bench;

namespace {

std::string machine_json(const std::string& injection) {
  const MachineInfo mi = machine_info();
  nlohmann::json j{{"cpu_model", mi.cpu_model},
                   {"cores", mi.cores},
                   {"memory_bytes", mi.memory_bytes},
                   {"hostname", mi.hostname}};
  if (!injection.empty()) j["test_injection"] = injection;
  return j.dump();
}

std::string self_path(const std::string& given) {
  if (!given.empty()) return given;
  std::error_code ec;
  const auto p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("/proc/self/exe", "cannot find this executable: " + ec.message());
  return p.string();
}

// Cells whose timings are checked run alone: components, and runs with timing checks.
bool exclusive(const BenchCell& c) {
  return c.kind == "component" || !c.timing_checks.empty();
}

}  // namespace

BenchOutcome run_bench(const BenchOptions& o, const std::atomic<bool>* stop) {
  const auto t0 = std::chrono::steady_clock::now();
  BenchMatrix m;
  std::vector<BenchCell> all;
  try {  // a bad matrix is a usage error (exit 2), naming the file and key
    m = load_bench_matrix(o.matrix_path);
    all = expand_cells(m);
  } catch (const UsageError&) {
    throw;
  } catch (const Error& e) {
    throw UsageError("", e.what());
  }
  const std::vector<BenchCell> cells = shard_cells(all, o.shard);
  const std::string injection = injection_text();
  nlohmann::json probe = nlohmann::json::object();
  apply_injection(injection, probe);  // a bad value is a usage error before anything runs
  const std::string out_dir =
      !o.out_dir.empty() ? o.out_dir
                         : "runs/bench/" + m.name +
                               (o.shard.sharded() ? "/shard" + std::to_string(o.shard.index) +
                                                        "of" + std::to_string(o.shard.count)
                                                  : "");
  create_output_dir(out_dir);
  const std::string self = self_path(o.self_binary);

  Store store(o.store);
  Night night;
  night.matrix = m.name;
  night.matrix_hash = matrix_hash(m, all);
  night.git_commit = build_commit();
  night.machine_fingerprint = machine_fingerprint();
  night.machine_json = machine_json(injection);
  night.shard = o.shard.text();
  night.started_at = utc_now_iso8601();
  night.status = "running";
  std::set<std::string> finished;
  BenchOutcome out;
  if (const auto old = o.new_night ? std::nullopt : store.resumable(night)) {
    night = *old;
    for (const CellRow& c : store.cells(night.id))
      if (c.status == "done") finished.insert(c.cell_key + " " + c.config_hash);
    store.end_night(night.id, "running", "");
    std::fprintf(stderr, "bench: resuming night %lld (%zu cells finished)\n",
                 static_cast<long long>(night.id), finished.size());
  } else {
    if (o.require_resume)
      throw Error(o.store, "--resume: no incomplete night of matrix " + m.name +
                               " at this commit and shard on this machine");
    night.id = store.add_night(night);
  }
  out.night_id = night.id;
  out.cells = static_cast<int>(cells.size());

  std::deque<const BenchCell*> timed, runs;  // timed: one at a time
  for (const BenchCell& c : cells) {
    if (finished.count(c.key + " " + c.config_hash)) {
      ++out.cells_skipped;
      continue;
    }
    (exclusive(c) ? timed : runs).push_back(&c);
  }
  const std::size_t todo = timed.size() + runs.size();
  ProgressLine progress("bench " + m.name, todo, "cells");
  std::vector<std::unique_ptr<CellJob>> active;
  const auto record = [&](const CellJob& job) {
    CellRow row = job.row();
    row.night_id = night.id;
    store.put_cell(row);
    ++out.cells_run;
    if (row.status != "done") {
      ++out.cells_failed;
      std::fprintf(stderr, "bench: cell %s failed: %s\n", row.cell_key.c_str(), row.error.c_str());
    }
  };
  const auto start = [&](const BenchCell* c) {
    auto job =
        std::make_unique<CellJob>(*c, m, (fs::path(out_dir) / "cells" / c->key).string(), self);
    job->start();
    active.push_back(std::move(job));
  };
  const int jobs = std::max(1, o.jobs);
  while (!timed.empty() || !runs.empty() || !active.empty()) {
    if (stop && stop->load()) {
      for (auto& j : active) {
        j->stop("interrupted (the bench was stopped by a signal)");
        record(*j);
      }
      active.clear();
      out.interrupted = true;
      break;
    }
    if (active.empty() && !timed.empty()) {
      start(timed.front());  // alone: nothing runs beside a timed cell
      timed.pop_front();
    }
    const bool exclusive_running = std::any_of(active.begin(), active.end(),
                                               [](const auto& j) { return exclusive(j->cell()); });
    while (timed.empty() && !exclusive_running && !runs.empty() &&
           static_cast<int>(active.size()) < jobs) {
      start(runs.front());
      runs.pop_front();
    }
    for (auto it = active.begin(); it != active.end();) {
      if ((*it)->poll()) {
        record(**it);
        it = active.erase(it);
      } else {
        ++it;
      }
    }
    if (o.progress) {
      char rate[48];
      std::snprintf(rate, sizeof rate, ", %.1f cells/min",
                    60.0 * out.cells_run / std::max(1e-9, progress.elapsed_s()));
      progress.update(out.cells_run, "running " + std::to_string(active.size()) + ", failed " +
                                         std::to_string(out.cells_failed) + rate);
    }
    ::usleep(50000);
  }
  if (o.progress) progress.finish("failed " + std::to_string(out.cells_failed));

  int done = 0;
  for (const CellRow& c : store.cells(night.id)) done += c.status == "done";
  const std::string status = done == static_cast<int>(cells.size()) && !out.interrupted ? "done"
                             : done > 0                                                 ? "partial"
                                                                                        : "failed";
  store.end_night(night.id, status, utc_now_iso8601());
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BenchOutcome r =
      report_bench_night(o.store, night.id, o.baseline_night, out_dir, m.tolerance, wall_s);
  r.cells = out.cells;
  r.cells_run = out.cells_run;
  r.cells_skipped = out.cells_skipped;
  r.cells_failed = out.cells_failed;
  r.interrupted = out.interrupted;
  return r;
}

BenchOutcome report_bench_night(const std::string& store_path, std::int64_t night_id,
                                std::int64_t baseline_night, const std::string& out_dir,
                                double tolerance, double wall_s) {
  Store store(store_path);
  const auto night = store.night(night_id);
  if (!night) throw Error(store_path, "no bench night " + std::to_string(night_id));
  ReportInput in;
  in.night = *night;
  if (baseline_night > 0) {
    in.baseline = store.night(baseline_night);
    if (!in.baseline)
      throw UsageError("bench --baseline",
                       "no night " + std::to_string(baseline_night) + " in " + store_path);
  } else {
    in.baseline = store.baseline_for(*night);
  }
  in.cells = store.cells(night_id);
  in.checks = compare_cells(
      in.cells, in.baseline ? store.cells(in.baseline->id) : std::vector<CellRow>{}, tolerance);
  in.tolerance = tolerance;
  const auto mj = nlohmann::json::parse(night->machine_json, nullptr, false);
  if (mj.is_object()) in.injection = mj.value("test_injection", std::string());
  in.wall_s = wall_s;
  create_output_dir(out_dir);
  write_report_md(in, (fs::path(out_dir) / "report.md").string());
  write_junit_xml(in, (fs::path(out_dir) / "junit.xml").string());
  nlohmann::json summary = summary_json(in);
  // Each metric over this matrix's nights on this machine (the dashboard's /bench page
  // draws the same), linked from report.md.
  const auto trends =
      server::write_bench_trend_plots(store_path, night->matrix, night->machine_fingerprint,
                                      (fs::path(out_dir) / "trends").string());
  if (!trends.empty()) {
    std::ofstream md(fs::path(out_dir) / "report.md", std::ios::app);
    md << "\n## Trends over nights (this machine)\n\n";
    for (const std::string& t : trends) {
      const std::string name = fs::path(t).filename().string();
      md << "![" << fs::path(t).stem().string() << "](trends/" << name << ")\n";
      summary["trend_plots"].push_back("trends/" + name);
    }
  }
  BenchOutcome r;
  r.night_id = night_id;
  r.baseline_id = in.baseline ? in.baseline->id : 0;
  r.checks = static_cast<int>(in.checks.size());
  for (const Check& c : in.checks) r.regressions += c.verdict == "regression";
  r.out_dir = out_dir;
  write_file_atomic((fs::path(out_dir) / "summary.json").string(), summary.dump(2) + "\n");
  return r;
}

}  // namespace coopsim::jobs
