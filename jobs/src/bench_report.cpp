// report.md (a table per cell: value, baseline, ratio, verdict) and summary.json of a
// night against its baseline.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "bench_internal.hpp"
#include "coopsim/common/atomic_file.hpp"

namespace fs = std::filesystem;

namespace coopsim::jobs::bench {

namespace {

std::string fmt(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

int count(const std::vector<Check>& checks, const char* verdict) {
  int n = 0;
  for (const Check& c : checks) n += c.verdict == verdict;
  return n;
}

}  // namespace

void write_report_md(const ReportInput& in, const std::string& path) {
  std::string s =
      "# Benchmark night " + std::to_string(in.night.id) + ": " + in.night.matrix + "\n\n";
  if (!in.injection.empty())
    s += "**TEST INJECTION ACTIVE: COOPSIM_BENCH_INJECT=" + in.injection +
         "** (the measured numbers were altered on purpose to test the regression check; this "
         "night is never a baseline)\n\n";
  const auto machine = nlohmann::json::parse(in.night.machine_json, nullptr, false);
  s += "| | |\n| --- | --- |\n";
  s += "| commit | `" + in.night.git_commit + "` |\n";
  s += "| machine | " + (machine.is_object() ? machine.value("cpu_model", std::string("?")) : "?") +
       ", " + (machine.is_object() ? std::to_string(machine.value("cores", 0)) : "?") +
       " cores (fingerprint `" + in.night.machine_fingerprint + "`) |\n";
  s += "| shard | " + (in.night.shard.empty() ? std::string("all cells") : in.night.shard) + " |\n";
  s += "| status | " + in.night.status + ", started " + in.night.started_at + ", ended " +
       in.night.ended_at + " |\n";
  s += "| baseline | " +
       (in.baseline ? "night " + std::to_string(in.baseline->id) + " (commit `" +
                          in.baseline->git_commit + "`, " + in.baseline->started_at + ")"
                    : std::string("none (first night of this matrix on this machine)")) +
       " |\n";
  s += "| verdicts | " + std::to_string(count(in.checks, "regression")) + " regression, " +
       std::to_string(count(in.checks, "failed")) + " failed cell, " +
       std::to_string(count(in.checks, "improved")) + " improved, " +
       std::to_string(count(in.checks, "ok")) + " ok, " + std::to_string(count(in.checks, "new")) +
       " new |\n\n";
  s += "Rules: quality metrics (AP, IoU, bytes, partners, collisions, hard brakes) are compared "
       "exactly, as a run repeats bit for bit for a seed; timings: the median of the cell's "
       "repetitions against the baseline's [min, max] widened by " +
       fmt(100 * in.tolerance) + "% of the baseline median, in the worse direction only.\n\n";
  std::map<std::string, std::vector<const Check*>> by_cell;
  for (const Check& c : in.checks) by_cell[c.cell_key].push_back(&c);
  for (const CellRow& cell : in.cells) {
    s += "## " + cell.cell_key + "\n\n";
    if (cell.status != "done") {
      s += "**FAILED**: " + cell.error + " (`" + cell.out_dir + "`)\n\n";
      continue;
    }
    s += "| metric | value | baseline | ratio | verdict |\n| --- | ---: | ---: | ---: | --- |\n";
    for (const Check* c : by_cell[cell.cell_key]) {
      if (c->metric == "completed") continue;
      std::string verdict = c->verdict == "regression" ? "**REGRESSION**"
                            : c->verdict == "new"      ? "new: " + c->message
                                                       : c->verdict;
      if (c->metric == "rss_growth") verdict += ": " + c->message;  // baseline = the limit
      s += "| " + c->metric + " | " + (c->has_value ? fmt(c->value) : "-") + " | " +
           (c->has_baseline ? fmt(c->baseline) : "-") + " | " +
           (c->has_value && c->has_baseline && c->baseline != 0 ? fmt(c->value / c->baseline)
                                                                : "-") +
           " | " + verdict + " |\n";
    }
    std::string info;
    for (const auto& [name, v] : cell.metrics.items())
      if (v.is_number() && metric_info(name).kind != MetricKind::quality)
        info += (info.empty() ? "" : ", ") + name + " " + fmt(v.get<double>());
    s += "\nAlso measured: " + info + "\n\n";
    // A soak cell's memory over its wall time (bench_memory.cpp), one picture per repetition.
    for (int rep = 0; rep < 100; ++rep) {
      const fs::path svg = fs::path(cell.out_dir) / ("rep" + std::to_string(rep) + ".memory.svg");
      std::error_code ec;
      if (!fs::exists(svg, ec)) break;
      const std::string rel = fs::relative(svg, fs::absolute(path).parent_path(), ec).string();
      s += "![memory, repetition " + std::to_string(rep) + "](" + (ec ? svg.string() : rel) +
           ")\n\n";
    }
  }
  write_file_atomic(path, s);
}

nlohmann::json summary_json(const ReportInput& in) {
  nlohmann::json regressions = nlohmann::json::array(), failed = nlohmann::json::array();
  for (const Check& c : in.checks) {
    if (c.verdict == "regression")
      regressions.push_back({{"cell", c.cell_key}, {"metric", c.metric}, {"message", c.message}});
    if (c.verdict == "failed") failed.push_back({{"cell", c.cell_key}, {"error", c.message}});
  }
  nlohmann::json cells = nlohmann::json::array();
  for (const CellRow& c : in.cells)
    cells.push_back({{"key", c.cell_key},
                     {"kind", c.kind},
                     {"status", c.status},
                     {"error", c.error},
                     {"config_hash", c.config_hash},
                     {"metrics", c.metrics},
                     {"out_dir", c.out_dir}});
  return {{"night", in.night.id},
          {"matrix", in.night.matrix},
          {"matrix_hash", in.night.matrix_hash},
          {"git_commit", in.night.git_commit},
          {"machine_fingerprint", in.night.machine_fingerprint},
          {"shard", in.night.shard},
          {"status", in.night.status},
          {"baseline", in.baseline ? nlohmann::json(in.baseline->id) : nlohmann::json(nullptr)},
          {"tolerance", in.tolerance},
          {"test_injection", in.injection},
          {"wall_s", in.wall_s},
          {"checks", in.checks.size()},
          {"regressions", regressions},
          {"failed_cells", failed},
          {"improved", count(in.checks, "improved")},
          {"cells", cells}};
}

}  // namespace coopsim::jobs::bench
