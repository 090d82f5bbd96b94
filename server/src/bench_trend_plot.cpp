// Benchmark trend plots (bench_history.hpp): one SVG per metric, nights on x.
#include <cctype>
#include <filesystem>
#include <set>

#include "coopsim/common/atomic_file.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/server/bench_history.hpp"
#include "coopsim/server/svg_plot.hpp"

namespace coopsim::server {

namespace {

// "#12 12-14" from a night's id and its UTC ISO 8601 start.
std::string night_tick(const BenchNightInfo& n) {
  const std::string day = n.started_at.size() >= 10 ? n.started_at.substr(5, 5) : n.started_at;
  return "#" + std::to_string(n.id) + (day.empty() ? "" : " " + day);
}

std::string file_name(const std::string& metric) {
  std::string out = "trend_";
  for (const char c : metric)
    out +=
        (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return out + ".svg";
}

}  // namespace

std::string render_bench_trend_svg(const BenchTrend& t, const std::string& metric) {
  SvgPlot p;
  p.title = t.matrix + ": " + metric + " over nights";
  p.x_label = "night (machine " + t.machine_fingerprint + ")";
  p.y_label = metric;
  p.y_from_zero = false;  // a timing's drift reads better on its own range
  for (std::size_t i = 0; i < t.nights.size(); ++i)
    p.x_ticks.push_back({static_cast<double>(i), night_tick(t.nights[i])});
  bool any_reps = false;
  for (const BenchSeries& s : t.series) {
    if (s.metric != metric) continue;
    SvgSeries c;
    c.name = s.cell_key;
    c.max_x_gap = 1;  // consecutive nights only
    for (const BenchPoint& pt : s.points) {
      c.x.push_back(static_cast<double>(pt.night_index));
      c.y.push_back(pt.value);
      c.y_lo.push_back(pt.lo);
      c.y_hi.push_back(pt.hi);
      any_reps = any_reps || pt.reps > 1;
    }
    p.series.push_back(std::move(c));
  }
  if (p.series.empty())
    throw Error("bench matrix '" + t.matrix + "'", "no night has metric '" + metric + "'");
  if (any_reps) p.title += " (median of repetitions, whiskers: min-max)";
  return render_svg_plot(p);
}

std::vector<std::string> write_bench_trend_plots(const std::string& store_path,
                                                 const std::string& matrix,
                                                 const std::string& machine_fingerprint,
                                                 const std::string& out_dir) {
  const BenchTrend t = BenchHistory(store_path).trend(matrix, machine_fingerprint);
  std::vector<std::string> files;
  const std::vector<std::string> metrics = t.metrics();
  if (metrics.empty()) return files;
  create_output_dir(out_dir);
  std::set<std::string> taken;  // "a b" and "a_b" would share a name
  for (const std::string& m : metrics) {
    const std::string base = file_name(m);
    std::string name = base;
    for (int k = 2; !taken.insert(name).second; ++k)
      name = base.substr(0, base.size() - 4) + "_" + std::to_string(k) + ".svg";
    files.push_back((std::filesystem::path(out_dir) / name).string());
    write_file_atomic(files.back(), render_bench_trend_svg(t, m));
  }
  return files;
}

}  // namespace coopsim::server
