#pragma once
// `coopsim bench`: the nightly benchmark matrix (issue 18).
//
// A matrix file (bench/nightly.yaml, bench/smoke.yaml) expands to cells: closed-loop
// runs (scenarios x methods x connectivity profiles x CAV counts x seeds) and component
// benchmarks (the bench_* programs, as ratios). Each cell runs as its own child
// process (`coopsim-torch run ...` with its own --out folder and, as every embedded run,
// its own DDS discovery tag), up to --jobs at once, with a per-process timeout; the
// results go to two tables of the SQLite run store (bench_store.cpp), one transaction
// per cell, and a night is compared with a baseline night (bench_regression.cpp) into
// report.md, junit.xml and summary.json.
#include <atomic>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace coopsim::jobs {

// ---- matrix (bench_matrix.cpp) ----

struct BenchOutage {         // a connectivity `outages` entry (comm/connectivity_config.hpp)
  std::string cav;           // "*" = every CAV; empty when `area` is set
  std::vector<double> area;  // xmin, ymin, xmax, ymax
  int begin_step = 0, end_step = 0;
};

struct BenchConnectivity {  // one named profile; unset values keep the manifest's
  std::string name;
  double range_m = -1.0;  // < 0: the manifest's
  double loss = -1.0;     // Bernoulli p; < 0: the manifest's
  int latency_steps = -1;
  std::int64_t budget_bytes_per_step = -1;
  std::string budget_policy;  // drop | lower_ratio | "" (the manifest's)
  std::vector<BenchOutage> outages;
};

// Process memory sampled while each run of a group runs (a soak, bench/soak.yaml): the
// RSS of the run's process group every `sample_s`; after the first `warmup_frac` of the
// wall time the peak may exceed the highest RSS of that part by at most `max_growth` (a check of
// the night, as absolute as the "completed" one: no baseline needed).
struct BenchMemory {
  double sample_s = 0;  // 0: not sampled
  double warmup_frac = 0.10;
  double max_growth = 0.10;
  bool enabled() const { return sample_s > 0; }
};

struct BenchRunGroup {
  std::vector<std::string> scenarios;  // manifest paths, resolved
  std::vector<std::string> methods;
  std::vector<BenchConnectivity> connectivity;
  std::vector<int> cavs;  // --cavs N of each run (the first N to depart); 0: the manifest's
  std::vector<std::uint64_t> seeds;
  int steps = 60;
  int repetitions = 1;  // runs per cell: timings become lists, quality must repeat
  int threads = 2;      // --threads of each run
  // Checked by the timing rule; a cell with timing checks runs alone. Default: none for
  // a single repetition (one sample taken beside other cells is noise: 30% between two
  // identical nights here), CPU ms per step (the run process's user + system time,
  // start-up included) for 2 or more. Wall-time metrics (real_time_factor,
  // mean_step_ms) move with whatever else the machine runs: stored, checked if listed.
  std::vector<std::string> timing_checks;
  BenchMemory memory;
};

struct BenchComponent {
  std::string name;                       // core_model | raycast | comm_latency | bridge
  std::map<std::string, double> numbers;  // frames, partners, seconds, steps
  std::string scenario;                   // bridge: manifest path
};

struct BenchMatrix {
  std::string file;  // where it was read
  std::string name;
  double timeout_s = 600.0;  // per child process
  double tolerance = 0.10;   // timing rule (bench_regression.hpp)
  int repetitions = 3;       // component repetitions
  int retries = 0;           // a failed child process is run again this often per cell
  std::string bin_dir;       // the bench_* programs (default: next to this binary)
  std::vector<BenchRunGroup> runs;
  std::vector<BenchComponent> components;
};

// Reads and checks a matrix; a bad value is a coopsim::Error naming the file and key.
BenchMatrix load_bench_matrix(const std::string& path);

// ---- cells (bench_cells.cpp) ----

struct BenchCell {
  std::string key;        // "run/urban_grid/core/ideal/cavs3/seed42", "component/raycast"
  std::string kind;       // run | component
  nlohmann::json config;  // everything the cell's result depends on
  std::string config_hash;
  // run cells
  std::string scenario;  // manifest path
  std::string method;
  BenchConnectivity connectivity;
  int cavs = 0, steps = 0, repetitions = 1, threads = 2;
  std::uint64_t seed = 0;
  std::vector<std::string> timing_checks;
  BenchMemory memory;
  // component cells
  BenchComponent component;
};

// Every cell, sorted by key (the order shards slice).
std::vector<BenchCell> expand_cells(const BenchMatrix& m);
// FNV-1a of the matrix name and every cell's key and config hash (16 hex digits).
std::string matrix_hash(const BenchMatrix& m, const std::vector<BenchCell>& cells);
std::string hex64(std::uint64_t v);

// ---- shards (bench_shard.cpp) ----

struct BenchShard {
  int index = 1, count = 1;  // 1-based index of count
  bool sharded() const { return count > 1; }
  std::string text() const;  // "2/3", "" when unsharded
};
// "I/N" (1 <= I <= N); a UsageError naming `where` otherwise.
BenchShard parse_shard(const std::string& text, const std::string& where);
// --shard when given, else SLURM_ARRAY_TASK_ID (- SLURM_ARRAY_TASK_MIN) of
// SLURM_ARRAY_TASK_COUNT, else Kubernetes' JOB_COMPLETION_INDEX of `shards_count`
// (--shards) or COOPSIM_BENCH_SHARDS; unsharded when none.
BenchShard shard_from_env(const std::string& shard_option, int shards_count);
// The cells whose index in the sorted list is index-1 modulo count.
std::vector<BenchCell> shard_cells(const std::vector<BenchCell>& sorted, const BenchShard& s);

// ---- the night (bench_night.cpp) ----

struct BenchOptions {
  std::string matrix_path;
  std::string store = "runs/bench.sqlite";
  std::string out_dir;  // default runs/bench/<matrix name>
  int jobs = 1;
  BenchShard shard;
  std::int64_t baseline_night = 0;  // 0: the previous complete night
  bool require_resume = false;      // --resume: fail when nothing to resume
  bool new_night = false;           // --new-night: never resume
  bool progress = true;
  std::string self_binary;  // coopsim-torch (default /proc/self/exe)
};

struct BenchOutcome {
  std::int64_t night_id = 0, baseline_id = 0;
  int cells = 0, cells_run = 0, cells_skipped = 0, cells_failed = 0;
  int checks = 0, regressions = 0;
  bool interrupted = false;
  std::string out_dir;
};

// Runs (or resumes) a night and writes its report; `stop` (SIGINT/SIGTERM) ends the
// running children and marks the night partial.
BenchOutcome run_bench(const BenchOptions& o, const std::atomic<bool>* stop);

// ---- merge (bench_merge.cpp) ----

struct BenchMergeResult {
  std::vector<std::int64_t> nights;  // the merged nights in the output store
  int cells_copied = 0;
};
// Joins shard stores: the shard nights of one matrix (name + hash), commit and shard
// count become one night whose shard text lists the shards it holds ("1,2,3/3"); a
// shard already held starts a night of its own (a second night of one commit), unless
// it is the same shard night again (merging a store twice changes nothing).
BenchMergeResult merge_bench_stores(const std::string& out_store,
                                    const std::vector<std::string>& in_stores);

// Report of a stored night against its baseline (used by run_bench and by merge).
// `tolerance`: the timing rule's (the matrix's); `wall_s` goes into summary.json.
BenchOutcome report_bench_night(const std::string& store, std::int64_t night_id,
                                std::int64_t baseline_night, const std::string& out_dir,
                                double tolerance = 0.10, double wall_s = 0.0);

// Every bench night and cell of a store as JSON ({"nights": [...], "cells": [...]}, the
// columns by name, metrics_json parsed): `coopsim bench show`.
nlohmann::json bench_store_json(const std::string& store);

}  // namespace coopsim::jobs
