#pragma once
// Process memory of a running job, as a soak measures it (bench/soak.yaml): the resident
// set of every process in a process group (a run and what it started: SUMO, agents),
// sampled over time, and what a leak would show in the samples.
#include <sys/types.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <vector>

namespace coopsim::jobs {

struct MemorySample {
  double t_s = 0;  // since the process started
  std::int64_t rss_kb = 0;
};

// Resident KiB of every process whose process group is `pgid` (/proc/<pid>/stat and
// statm); 0 when there is none.
std::int64_t process_group_rss_kb(pid_t pgid);

// What the samples say, as flat metrics: rss_warm_mb (the largest sample of the first
// `warmup_frac` of the time: start-up, model loading and the working set's first
// high-water mark), rss_warm_last_mb (its last sample), rss_peak_mb (the largest sample
// after it), rss_growth (peak / warm - 1; the soak's check), rss_final_mb, rss_max_mb,
// rss_slope_mb_per_h (least squares after the warm-up: a leak is a slope),
// memory_samples and memory_warmup_s. With fewer than 3 samples only memory_samples.
nlohmann::json memory_metrics(const std::vector<MemorySample>& samples, double warmup_frac);

}  // namespace coopsim::jobs
