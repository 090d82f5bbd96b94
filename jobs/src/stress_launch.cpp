// One count of a stress sweep: its processes started (the embedded `coopsim-torch run`,
// or the agents and then the bridge), watched every 20 ms (steps done from the run's
// connectivity.jsonl, one line per step; CPU and memory of each process), and reaped.
// The CPU window starts when the warm-up steps are done and ends at the last step, so
// process start-up (libtorch, the net, the Embree scene) and teardown stay out of it.
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <thread>

#include <unistd.h>

#include "coopsim/common/error.hpp"
#include "coopsim/common/output_dir.hpp"
#include "stress_parts.hpp"

namespace coopsim::jobs::stress {

namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string torch_binary(const StressConfig& cfg) {
  if (!cfg.torch_binary.empty()) return cfg.torch_binary;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("coopsim stress", "cannot find this executable: " + ec.message());
  return (self.parent_path() / "coopsim-torch").string();
}

// Lines written so far to a growing file (read from where the last call stopped).
class LineCounter {
 public:
  explicit LineCounter(std::string path) : path_(std::move(path)) {}
  int lines() {
    std::ifstream f(path_, std::ios::binary);
    if (!f) return lines_;
    f.seekg(offset_);
    char buf[65536];
    while (f.read(buf, sizeof buf) || f.gcount() > 0) {
      const std::streamsize n = f.gcount();
      for (std::streamsize i = 0; i < n; ++i) lines_ += buf[i] == '\n' ? 1 : 0;
      offset_ += n;
    }
    return lines_;
  }

 private:
  std::string path_;
  std::streamoff offset_ = 0;
  int lines_ = 0;
};

std::vector<std::string> model_args(const StressConfig& cfg) {
  std::vector<std::string> a = {"--method", cfg.method};
  if (cfg.seed) a.insert(a.end(), {"--seed", std::to_string(*cfg.seed)});
  if (!cfg.lidar_preset.empty()) a.insert(a.end(), {"--lidar", cfg.lidar_preset});
  if (cfg.azimuth_steps) a.insert(a.end(), {"--azimuth-steps", std::to_string(*cfg.azimuth_steps)});
  return a;
}

void append(std::vector<std::string>& a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
}

}  // namespace

CountRun launch_count(const StressConfig& cfg, int cavs, const std::vector<std::string>& ids,
                      const std::atomic<bool>* stop) {
  CountRun r;
  r.cavs = cavs;
  r.cav_ids.assign(ids.begin(), ids.begin() + cavs);
  r.dir = (fs::path(cfg.out_dir) / ("cavs_" + std::to_string(cavs))).string();
  fs::remove_all(r.dir);
  create_output_dir(r.dir);
  const std::string manifest = r.dir + "/scenario.yaml";
  write_count_manifest(cfg.scenario, r.cav_ids, manifest);
  const std::string bin = torch_binary(cfg);
  const std::string tag =
      "coopsim-stress-" + std::to_string(::getpid()) + "-" + std::to_string(cavs);
  const std::vector<std::string> common = {"--domain",     std::to_string(cfg.domain_id),
                                           "--domain-tag", tag,
                                           "--steps",      std::to_string(cfg.steps)};
  std::vector<std::string> common_dds = common;
  if (!cfg.dds_peers.empty() && cfg.hosts == 1) {
    std::string p;
    for (const std::string& a : cfg.dds_peers) p += (p.empty() ? "" : ",") + a;
    append(common_dds, {"--dds-peers", p});
  }
  std::unique_ptr<NetnsHosts> hosts;
  if (cfg.hosts > 1) hosts = std::make_unique<NetnsHosts>(cfg.hosts, r.dir + "/netns.log");
  auto on_host = [&](int h, std::vector<std::string> argv) {
    if (!hosts) return argv;
    std::vector<std::string> a = {"ip", "netns", "exec", hosts->ns(h)};
    append(a, argv);
    append(a, {"--dds-interface", hosts->iface(h), "--dds-peers", hosts->peers()});
    return a;
  };

  std::vector<std::unique_ptr<Child>> children;
  const auto t_start = Clock::now();
  const bool distributed = cfg.agent_processes > 1;
  if (!distributed) {
    r.run_dir = r.dir + "/run";
    std::vector<std::string> a = {bin, "run", manifest, "--out", r.run_dir, "--png-frames", "0",
                                  "--no-progress", "--threads",
                                  // One torch thread per agent at every count: 1 CAV with 2
                                  // torch threads measured 319 CPU ms / agent-step on a
                                  // busy 2-core machine, 2 CAVs with one each 40.
                                  std::to_string(std::min(cfg.threads, cavs)), "--ready-timeout-ms",
                                  std::to_string(cfg.ready_timeout_ms), "--gather-timeout-ms",
                                  std::to_string(cfg.ready_timeout_ms)};
    append(a, common_dds);
    append(a, model_args(cfg));
    children.push_back(std::make_unique<Child>("run", a, r.dir + "/run.log"));
  } else {
    r.agent_processes = std::min(cfg.agent_processes, cavs);
    for (int k = 0; k < r.agent_processes; ++k) {
      std::string mine;  // round robin: partners sit in other processes
      for (int i = k; i < cavs; i += r.agent_processes) mine += (mine.empty() ? "" : ",") + ids[i];
      const std::string out = r.dir + "/agent_" + std::to_string(k);
      r.agent_dirs.push_back(out);
      std::vector<std::string> a = {bin,
                                    "agent",
                                    manifest,
                                    "--cavs",
                                    mine,
                                    "--out",
                                    out,
                                    "--threads",
                                    "1",
                                    "--idle-timeout-s",
                                    "120",
                                    "--gather-timeout-ms",
                                    std::to_string(cfg.ready_timeout_ms)};
      append(a, common_dds);
      append(a, model_args(cfg));
      children.push_back(std::make_unique<Child>(
          "agent_" + std::to_string(k), on_host(hosts ? k % cfg.hosts : 0, a), out + ".log"));
    }
    r.run_dir = r.dir + "/bridge";
    std::vector<std::string> a = {bin,
                                  "bridge",
                                  manifest,
                                  "--out",
                                  r.run_dir,
                                  "--agent-processes",
                                  std::to_string(r.agent_processes),
                                  "--png-frames",
                                  "0",
                                  "--no-progress",
                                  "--ready-timeout-ms",
                                  std::to_string(cfg.ready_timeout_ms)};
    append(a, common_dds);
    append(a, model_args(cfg));
    children.push_back(std::make_unique<Child>("bridge", on_host(0, a), r.dir + "/bridge.log"));
  }

  Child& main = *children.back();  // the run, or the bridge: it counts the steps
  LineCounter steps_done(r.run_dir + "/connectivity.jsonl");
  std::vector<double> cpu_start(children.size(), 0.0), cpu_end(children.size(), 0.0);
  std::optional<Clock::time_point> t_window_start, t_window_end, t_main_end;
  int polls = 0;
  while (true) {
    const int done = steps_done.lines();
    const auto now = Clock::now();
    auto snapshot = [&](std::vector<double>& into) {
      for (size_t i = 0; i < children.size(); ++i) into[i] = children[i]->cpu_s();
    };
    if (!t_window_start && done >= cfg.warmup_steps) {
      snapshot(cpu_start);
      t_window_start = now;
    }
    if (t_window_start && !t_window_end && done >= cfg.steps) {
      snapshot(cpu_end);
      t_window_end = now;
      r.window_steps = cfg.steps - cfg.warmup_steps;
    }
    if (++polls % 10 == 0)
      for (auto& c : children) c->sample_memory();
    bool any = false;
    for (auto& c : children) any = c->running() || any;
    if (!any) break;
    if (!main.running() && !t_main_end) t_main_end = now;
    const double age_s = std::chrono::duration<double>(now - t_start).count();
    const bool stopped = stop && stop->load();
    const bool orphaned =  // the bridge ended; agents still waiting for worlds
        t_main_end && std::chrono::duration<double>(now - *t_main_end).count() > 15.0;
    if (stopped || orphaned || age_s > cfg.run_timeout_s) {
      r.error = stopped    ? "stopped by a signal"
                : orphaned ? "the run ended; its agent processes did not within 15 s (killed)"
                           : "still running after --run-timeout-s " +
                                 std::to_string(cfg.run_timeout_s) + " (killed)";
      for (auto& c : children) c->kill_now();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const auto t_end = Clock::now();
  r.wall_total_s = std::chrono::duration<double>(t_end - t_start).count();
  if (t_window_start && t_window_end)
    r.wall_window_s = std::chrono::duration<double>(*t_window_end - *t_window_start).count();
  for (size_t i = 0; i < children.size(); ++i) {
    Child& c = *children[i];
    CountRun::Process p;
    p.role = c.role();
    p.log = c.log();
    p.exit_code = c.exit_code();
    p.cpu_total_s = c.cpu_s();
    p.cpu_window_s = t_window_end ? cpu_end[i] - cpu_start[i] : 0.0;
    p.peak_rss_kb = c.peak_rss_kb();
    if (p.exit_code != 0 && r.error.empty())
      r.error = c.role() + " exited " + std::to_string(p.exit_code) + " (log " + c.log() + ")";
    r.processes.push_back(p);
  }
  if (r.error.empty() && !t_window_end)
    r.error = "the run ended before its last step (" + std::to_string(steps_done.lines()) + " of " +
              std::to_string(cfg.steps) + ")";
  return r;
}

}  // namespace coopsim::jobs::stress
