// The resident memory of a process group, from /proc (coopsim/jobs/process_memory.hpp).
#include <dirent.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "coopsim/jobs/process_memory.hpp"

namespace coopsim::jobs {

namespace {

// The process group of /proc/<pid>/stat: field 5, after the command name in
// parentheses (which may itself hold spaces and parentheses: split at the last ')').
long stat_pgrp(const std::string& pid) {
  std::ifstream in("/proc/" + pid + "/stat");
  std::string text;
  if (!std::getline(in, text)) return -1;
  const auto close = text.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream rest(text.substr(close + 1));
  std::string state;
  long ppid = 0, pgrp = -1;
  rest >> state >> ppid >> pgrp;
  return rest ? pgrp : -1;
}

// Resident pages of /proc/<pid>/statm (second field), in KiB.
std::int64_t statm_rss_kb(const std::string& pid) {
  std::ifstream in("/proc/" + pid + "/statm");
  std::int64_t size = 0, resident = 0;
  if (!(in >> size >> resident)) return 0;
  return resident * (::sysconf(_SC_PAGESIZE) / 1024);
}

}  // namespace

std::int64_t process_group_rss_kb(pid_t pgid) {
  DIR* proc = ::opendir("/proc");
  if (!proc) return 0;
  std::int64_t total = 0;
  while (const dirent* e = ::readdir(proc)) {
    if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
    const std::string pid = e->d_name;
    // A process that ends between readdir and the reads reads as 0: it holds nothing.
    if (stat_pgrp(pid) == static_cast<long>(pgid)) total += statm_rss_kb(pid);
  }
  ::closedir(proc);
  return total;
}

nlohmann::json memory_metrics(const std::vector<MemorySample>& samples, double warmup_frac) {
  nlohmann::json m = nlohmann::json::object();
  m["memory_samples"] = samples.size();
  if (samples.size() < 3) return m;  // too short to tell a warm-up from the rest
  const double end_s = samples.back().t_s;
  const double warm_end_s = warmup_frac * end_s;
  std::size_t first_after = 0;
  while (first_after < samples.size() && samples[first_after].t_s <= warm_end_s) ++first_after;
  // At least one sample on each side of the warm-up's end.
  first_after = std::clamp<std::size_t>(first_after, 1, samples.size() - 1);
  // The reference is the highest RSS of the warm-up, not its last sample: a process
  // reaches its working set in steps (a pool grows once, the first frame with four
  // partners), and the first soak here stepped from 314 to 375 MB once, 9 minutes into
  // 90, then held it for the rest: a leak grows past the warm-up's high-water mark, a
  // working set does not.
  double warm_kb = 0;
  for (std::size_t i = 0; i < first_after; ++i)
    warm_kb = std::max(warm_kb, static_cast<double>(samples[i].rss_kb));
  double peak_kb = 0, sum_t = 0, sum_y = 0, sum_tt = 0, sum_ty = 0;
  const double n = static_cast<double>(samples.size() - first_after);
  for (std::size_t i = first_after; i < samples.size(); ++i) {
    const double t_h = samples[i].t_s / 3600.0, y = samples[i].rss_kb / 1024.0;
    peak_kb = std::max(peak_kb, static_cast<double>(samples[i].rss_kb));
    sum_t += t_h;
    sum_y += y;
    sum_tt += t_h * t_h;
    sum_ty += t_h * y;
  }
  const double var_t = sum_tt - sum_t * sum_t / n;
  m["rss_warm_mb"] = warm_kb / 1024.0;
  m["rss_peak_mb"] = peak_kb / 1024.0;
  m["rss_final_mb"] = samples.back().rss_kb / 1024.0;
  m["rss_max_mb"] = std::max(peak_kb, warm_kb) / 1024.0;
  m["rss_warm_last_mb"] = samples[first_after - 1].rss_kb / 1024.0;
  if (warm_kb > 0) m["rss_growth"] = peak_kb / warm_kb - 1.0;
  // Least-squares slope after the warm-up, MB per hour of wall time: a leak is a slope.
  if (n >= 2 && var_t > 0) m["rss_slope_mb_per_h"] = (sum_ty - sum_t * sum_y / n) / var_t;
  m["memory_warmup_s"] = samples[first_after - 1].t_s;
  return m;
}

}  // namespace coopsim::jobs
