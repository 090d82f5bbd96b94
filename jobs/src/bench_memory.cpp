// A soak cell's memory series (bench/soak.yaml) as CSV and SVG, next to its repetition's
// output: what the report shows for a cell with `memory:`.
#include <cstdio>
#include <sstream>

#include "bench_internal.hpp"
#include "coopsim/common/atomic_file.hpp"
#include "coopsim/jobs/process_memory.hpp"
#include "coopsim/server/svg_plot.hpp"

namespace coopsim::jobs::bench {

void write_memory_series(const std::vector<MemorySample>& samples, const std::string& csv_path,
                         const std::string& svg_path, const std::string& title, double warmup_frac,
                         double max_growth) {
  std::ostringstream csv;
  csv << "t_s,rss_mb\n";
  server::SvgSeries rss;
  rss.name = "RSS of the cell's processes";
  rss.markers = false;
  for (const MemorySample& s : samples) {
    char line[64];
    std::snprintf(line, sizeof line, "%.3f,%.3f\n", s.t_s, s.rss_kb / 1024.0);
    csv << line;
    rss.x.push_back(s.t_s / 60.0);
    rss.y.push_back(s.rss_kb / 1024.0);
  }
  write_file_atomic(csv_path, csv.str());
  if (samples.size() < 2) return;
  server::SvgPlot plot;
  plot.title = title;
  plot.x_label = "wall time (min)";
  plot.y_label = "resident memory (MB)";
  plot.series.push_back(std::move(rss));
  const nlohmann::json m = memory_metrics(samples, warmup_frac);
  if (m.contains("rss_warm_mb")) {
    const double warm_mb = m["rss_warm_mb"].get<double>();
    plot.hlines.push_back({"highest in the warm-up", warm_mb});
    char limit[64];
    std::snprintf(limit, sizeof limit, "limit (+%.0f%%)", 100.0 * max_growth);
    if (max_growth > 0) plot.hlines.push_back({limit, warm_mb * (1.0 + max_growth)});
  }
  server::write_svg_plot(svg_path, plot);
}

}  // namespace coopsim::jobs::bench
