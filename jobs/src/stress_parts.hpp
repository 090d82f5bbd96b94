#pragma once
// The parts of `coopsim stress` (jobs/stress.hpp), one idea per file:
//   stress_process.cpp   a child process measured from outside (/proc, wait4)
//   stress_manifest.cpp  the per-count manifest (the scenario's first N CAV ids)
//   stress_netns.cpp     N network namespaces on one bridge, as N hosts
//   stress_launch.cpp    one count's processes, started, watched, reaped
//   stress_measure.cpp   one count's figures from its processes and files
//   stress_report.cpp    stress.json, stress.md, the table, the plot and its knee
//   stress_run.cpp       the sweep
#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "coopsim/jobs/stress.hpp"

namespace coopsim::jobs::stress {

// fork + exec of argv with stdout and stderr in `log`; its CPU time and peak memory
// are read from /proc while it runs and from wait4's rusage when it ends.
class Child {
 public:
  Child(std::string role, const std::vector<std::string>& argv, std::string log);
  ~Child();  // kills and reaps a child still running
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  bool running();                                    // reaps it (non-blocking) when it has ended
  double cpu_s();                                    // user + system so far (final once ended)
  long peak_rss_kb() const { return peak_rss_kb_; }  // max of VmHWM seen and ru_maxrss
  void sample_memory();                              // reads VmHWM while it runs
  void kill_now();                                   // SIGKILL, then reaped
  int exit_code() const { return exit_code_; }       // -1 while running; 128 + signal if killed
  const std::string& role() const { return role_; }
  const std::string& log() const { return log_; }

 private:
  void reap(int status, const struct rusage& ru);
  std::string role_, log_;
  pid_t pid_ = -1;
  int exit_code_ = -1;
  double final_cpu_s_ = 0.0;
  long peak_rss_kb_ = 0;
};

// The manifest's CAV ids (mode: ids). Error naming the file when it has fewer than
// `needed` or is not in ids mode (the stress runs must know their CAVs in advance:
// agent processes are given them by name).
std::vector<std::string> scenario_cav_ids(const std::string& scenario, int needed);
// Writes a copy of the manifest with `cavs: {mode: ids, ids: <ids>}` and an absolute
// sumocfg path to `path`.
void write_count_manifest(const std::string& scenario, const std::vector<std::string>& ids,
                          const std::string& path);

// Network namespaces coopsim_s<pid>_<i> with veth ends on one Linux bridge in the
// first, addresses 10.79.0.<i+1>/24. Deleted when this object ends.
class NetnsHosts {
 public:
  NetnsHosts(int hosts, const std::string& log);
  ~NetnsHosts();
  NetnsHosts(const NetnsHosts&) = delete;
  NetnsHosts& operator=(const NetnsHosts&) = delete;
  int size() const { return static_cast<int>(names_.size()); }
  const std::string& ns(int i) const { return names_.at(i); }
  const std::string& iface(int i) const { return ifaces_.at(i); }
  std::string peers() const;  // "10.79.0.1,10.79.0.2,..."

 private:
  void run(const std::string& cmd);
  std::string log_;
  std::vector<std::string> names_, ifaces_;
};

// One count's run, as launched and watched.
struct CountRun {
  int cavs = 0;
  int agent_processes = 0;           // 0: one embedded `coopsim run`
  std::vector<std::string> cav_ids;  // the count's CAVs
  std::string dir, run_dir;          // the count's folder; the run's (or bridge's) output
  std::vector<std::string> agent_dirs;
  double wall_total_s = 0.0;   // first spawn to last exit
  double wall_window_s = 0.0;  // after the warm-up steps to the last step
  int window_steps = 0;        // steps inside the window
  struct Process {
    std::string role, log;
    int exit_code = -1;
    double cpu_total_s = 0.0, cpu_window_s = 0.0;
    long peak_rss_kb = 0;
  };
  std::vector<Process> processes;
  std::string error;  // a failed or timed-out run: what happened
};

CountRun launch_count(const StressConfig& cfg, int cavs, const std::vector<std::string>& ids,
                      const std::atomic<bool>* stop);

// The count's entry of stress.json (see stress_measure.cpp for its fields).
nlohmann::json measure_count(const StressConfig& cfg, const CountRun& run);

// stress.json, stress.md, cost_per_agent_step.svg and .png in cfg.out_dir; returns the
// table printed.
std::string write_stress_report(const StressConfig& cfg, nlohmann::json& result);

}  // namespace coopsim::jobs::stress
