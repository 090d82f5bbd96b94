// Shards of a night: a deterministic slice of the sorted cell list (index modulo the
// shard count), chosen by --shard or by the cluster engine's array index: Slurm job
// arrays (SLURM_ARRAY_TASK_ID, from SLURM_ARRAY_TASK_MIN, of SLURM_ARRAY_TASK_COUNT) or
// a Kubernetes Indexed Job (JOB_COMPLETION_INDEX, 0-based; the count from --shards or
// COOPSIM_BENCH_SHARDS, which the manifest sets to its `completions`).
#include <cstdlib>
#include <string>

#include "coopsim/common/error.hpp"
#include "coopsim/jobs/bench.hpp"

namespace coopsim::jobs {

namespace {

bool parse_int(const std::string& s, long long& out) {
  if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
    return false;
  out = std::stoll(s);
  return true;
}

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

BenchShard checked(long long index, long long count, const std::string& where) {
  if (count < 1 || index < 1 || index > count)
    throw UsageError(where, "shard " + std::to_string(index) + " of " + std::to_string(count) +
                                ": expected 1 <= I <= N");
  return BenchShard{static_cast<int>(index), static_cast<int>(count)};
}

}  // namespace

std::string BenchShard::text() const {
  return sharded() ? std::to_string(index) + "/" + std::to_string(count) : "";
}

BenchShard parse_shard(const std::string& text, const std::string& where) {
  const auto slash = text.find('/');
  long long i = 0, n = 0;
  if (slash == std::string::npos || !parse_int(text.substr(0, slash), i) ||
      !parse_int(text.substr(slash + 1), n))
    throw UsageError(where, "'" + text + "' is not I/N (e.g. 2/3)");
  return checked(i, n, where);
}

BenchShard shard_from_env(const std::string& shard_option, int shards_count) {
  if (!shard_option.empty()) return parse_shard(shard_option, "bench --shard");
  long long id = 0, count = 0, min = 0;
  if (!env("SLURM_ARRAY_TASK_ID").empty()) {
    if (!parse_int(env("SLURM_ARRAY_TASK_ID"), id) ||
        !parse_int(env("SLURM_ARRAY_TASK_COUNT"), count))
      throw UsageError("SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT",
                       "not whole numbers: '" + env("SLURM_ARRAY_TASK_ID") + "', '" +
                           env("SLURM_ARRAY_TASK_COUNT") + "'");
    if (!env("SLURM_ARRAY_TASK_MIN").empty() && !parse_int(env("SLURM_ARRAY_TASK_MIN"), min))
      throw UsageError("SLURM_ARRAY_TASK_MIN", "not a whole number");
    return checked(id - min + 1, count, "SLURM_ARRAY_TASK_ID");
  }
  if (!env("JOB_COMPLETION_INDEX").empty()) {
    if (!parse_int(env("JOB_COMPLETION_INDEX"), id))
      throw UsageError("JOB_COMPLETION_INDEX", "not a whole number");
    count = shards_count;
    if (count <= 0 && !parse_int(env("COOPSIM_BENCH_SHARDS"), count))
      throw UsageError("JOB_COMPLETION_INDEX",
                       "set --shards N or COOPSIM_BENCH_SHARDS (the Job's completions)");
    return checked(id + 1, count, "JOB_COMPLETION_INDEX");
  }
  if (shards_count > 1)
    throw UsageError("bench --shards", "needs JOB_COMPLETION_INDEX (or use --shard I/N)");
  return BenchShard{};
}

std::vector<BenchCell> shard_cells(const std::vector<BenchCell>& sorted, const BenchShard& s) {
  if (!s.sharded()) return sorted;
  std::vector<BenchCell> out;
  for (std::size_t i = 0; i < sorted.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(s.count)) == s.index - 1)
      out.push_back(sorted[i]);
  return out;
}

}  // namespace coopsim::jobs
