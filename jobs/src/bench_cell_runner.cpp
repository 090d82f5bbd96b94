// One cell: its repetitions one after the other, each a child process with its own
// folder under the cell's. A run cell is `coopsim-torch run` (this binary) with the
// cell's options and --out rep<i>, so it gets a DDS discovery tag of its own
// (agent/run_setup.hpp: unique_run_tag) and never hears another cell; its metrics come
// from rep<i>/summary.json. A component cell is a bench program whose table is read
// back. The first failed repetition fails the cell with its cause.
#include <signal.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench_internal.hpp"
#include "coopsim/common/atomic_file.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/common/utc_time.hpp"

namespace fs = std::filesystem;

namespace coopsim::jobs::bench {

namespace {

// The shortest text that reads back as `v` ("0.3", not 0.29999999999999999).
std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Outages have no CLI option: the scenario manifest again, with its sumocfg made
// absolute and the profile's outages as its connectivity.outages.
std::string manifest_with_outages(const BenchCell& c, const std::string& dir) {
  YAML::Node root = YAML::LoadFile(c.scenario);
  const fs::path base = fs::path(c.scenario).parent_path();
  root["sumocfg"] =
      fs::absolute(base / root["sumocfg"].as<std::string>()).lexically_normal().string();
  YAML::Node outages(YAML::NodeType::Sequence);
  for (const BenchOutage& o : c.connectivity.outages) {
    YAML::Node e;
    if (!o.cav.empty()) e["cav"] = o.cav;
    for (double a : o.area) e["area"].push_back(a);
    e["begin_step"] = o.begin_step;
    e["end_step"] = o.end_step;
    outages.push_back(e);
  }
  root["connectivity"]["outages"] = outages;
  if (!root["name"]) root["name"] = base.filename().string();
  const std::string path = (fs::path(dir) / "scenario.yaml").string();
  std::ostringstream out;
  out << "# " << c.scenario << " with the bench profile's outages (coopsim bench)\n"
      << root << "\n";
  write_file_atomic(path, out.str());
  return path;
}

std::vector<std::string> run_argv(const BenchCell& c, const std::string& self,
                                  const std::string& dir, const std::string& rep_dir) {
  const BenchConnectivity& p = c.connectivity;
  const std::string manifest = p.outages.empty() ? c.scenario : manifest_with_outages(c, dir);
  std::vector<std::string> a{self,
                             "run",
                             manifest,
                             "--method",
                             c.method,
                             "--steps",
                             std::to_string(c.steps),
                             "--seed",
                             std::to_string(c.seed),
                             "--threads",
                             std::to_string(c.threads),
                             "--png-frames",
                             "0",
                             "--no-progress",
                             "--out",
                             rep_dir};
  // 0: the manifest's own CAVs (urban_grid's convoy cav0..cav4, as the main job runs);
  // N: `--cavs N`, the first N vehicles to depart, whoever they are.
  if (c.cavs > 0) a.insert(a.end(), {"--cavs", std::to_string(c.cavs)});
  if (p.range_m >= 0) a.insert(a.end(), {"--comm-range", num(p.range_m)});
  if (p.loss >= 0) a.insert(a.end(), {"--loss", num(p.loss)});
  if (p.latency_steps >= 0) a.insert(a.end(), {"--latency", std::to_string(p.latency_steps)});
  if (p.budget_bytes_per_step >= 0)
    a.insert(a.end(), {"--budget", std::to_string(p.budget_bytes_per_step)});
  if (!p.budget_policy.empty()) a.insert(a.end(), {"--budget-policy", p.budget_policy});
  return a;
}

}  // namespace

CellJob::CellJob(const BenchCell& cell, const BenchMatrix& m, const std::string& cell_dir,
                 const std::string& self_binary)
    : cell_(cell), matrix_(m), dir_(cell_dir), self_(self_binary) {
  row_.cell_key = cell.key;
  row_.kind = cell.kind;
  row_.config_hash = cell.config_hash;
  row_.config_json = cell.config.dump();
  row_.out_dir = cell_dir;
}

void CellJob::start() {
  row_.started_at = utc_now_iso8601();
  rep_ = 0;
  retries_ = 0;
  reps_.clear();
  std::error_code ec;
  fs::remove_all(dir_, ec);  // a resumed cell starts clean
  create_output_dir(dir_);
  start_rep();
}

void CellJob::start_rep() {
  const std::string tag = "rep" + std::to_string(rep_);
  const std::string so = (fs::path(dir_) / (tag + ".stdout")).string();
  const std::string se = (fs::path(dir_) / (tag + ".stderr")).string();
  std::vector<std::string> argv;
  if (cell_.kind == "run") {
    argv = run_argv(cell_, self_, dir_, (fs::path(dir_) / tag).string());
  } else {
    std::string why;
    const std::string bin =
        matrix_.bin_dir.empty() ? fs::path(self_).parent_path().string() : matrix_.bin_dir;
    argv = component_argv(cell_, bin, self_, why);
    if (!why.empty()) {
      row_.status = "failed";
      row_.error = why;
      row_.ended_at = utc_now_iso8601();
      return;
    }
  }
  std::ofstream(fs::path(dir_) / (tag + ".cmd")) << [&] {
    std::string s;
    for (const auto& a : argv) s += a + " ";
    return s + "\n";
  }();
  child_.start(argv, dir_, so, se, matrix_.timeout_s,
               cell_.kind == "run" ? cell_.memory.sample_s : 0.0,
               (fs::path(dir_) / (tag + ".memory.csv")).string());
}

bool CellJob::poll() {
  if (!row_.status.empty()) return true;
  std::string error;
  if (!child_.poll(error)) return false;
  if (!error.empty() && retries_ < matrix_.retries) {
    ++retries_;  // a transient failure (a benchmark's own timeout on a loaded machine)
    std::fprintf(stderr, "bench: cell %s: %s; running it again (retry %d of %d)\n",
                 cell_.key.c_str(), error.c_str(), retries_, matrix_.retries);
    start_rep();
    return !row_.status.empty();
  }
  if (!error.empty()) {
    row_.status = "failed";
    row_.error = (cell_.repetitions > 1 ? "repetition " + std::to_string(rep_) + ": " : "") + error;
    row_.ended_at = utc_now_iso8601();
    return true;
  }
  finish_rep();
  if (!row_.status.empty()) return true;
  if (++rep_ < cell_.repetitions) {
    start_rep();
    return !row_.status.empty();
  }
  row_.metrics = combine_reps(reps_);
  row_.metrics["retries"] = retries_;
  apply_injection(injection_text(), row_.metrics);
  row_.status = "done";
  row_.ended_at = utc_now_iso8601();
  return true;
}

void CellJob::finish_rep() {
  const std::string tag = "rep" + std::to_string(rep_);
  if (cell_.kind == "run") {
    const std::string path = (fs::path(dir_) / tag / "summary.json").string();
    nlohmann::json s;
    try {
      s = nlohmann::json::parse(read_text_file(path), nullptr, false);
    } catch (const Error&) {
      s = nullptr;
    }
    if (!s.is_object()) {
      row_.status = "failed";
      row_.error = path + ": missing or not JSON";
    } else {
      nlohmann::json m = run_metrics(s);
      m["cpu_s"] = child_.cpu_s();
      m["cpu_ms_per_step"] = 1000.0 * child_.cpu_s() / std::max(1, cell_.steps);
      if (cell_.memory.enabled()) {
        const auto& samples = child_.memory_samples();
        m.update(memory_metrics(samples, cell_.memory.warmup_frac));
        write_memory_series(samples, (fs::path(dir_) / (tag + ".memory.csv")).string(),
                            (fs::path(dir_) / (tag + ".memory.svg")).string(),
                            "Process memory of " + cell_.key + " (" + tag + ")",
                            cell_.memory.warmup_frac, cell_.memory.max_growth);
      }
      reps_.push_back(std::move(m));
    }
    return;
  }
  std::string why, out;
  try {
    out = read_text_file((fs::path(dir_) / (tag + ".stdout")).string());
  } catch (const Error&) {
  }
  reps_.push_back(component_metrics(cell_.component.name, out, why));
  reps_.back()["cpu_s"] = child_.cpu_s();
  if (!why.empty()) {
    row_.status = "failed";
    row_.error = why;
  }
  if (!row_.status.empty()) row_.ended_at = utc_now_iso8601();
}

void CellJob::stop(const std::string& why) {
  child_.kill_group(SIGTERM);
  std::string ignored;
  for (int i = 0; i < 50 && !child_.poll(ignored); ++i) ::usleep(100000);
  if (child_.running()) child_.kill_group(SIGKILL);
  for (int i = 0; i < 50 && !child_.poll(ignored); ++i) ::usleep(100000);
  row_.status = "failed";
  row_.error = why;
  row_.ended_at = utc_now_iso8601();
}

}  // namespace coopsim::jobs::bench
