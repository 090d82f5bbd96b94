#include "coopsim/server/eval_robustness_plot.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "coopsim/common/error.hpp"
#include "coopsim/common/image.hpp"
#include "coopsim/common/method_names.hpp"
#include "coopsim/server/plot.hpp"
#include "coopsim/server/svg_plot.hpp"
#include "eval_rows_file.hpp"

namespace coopsim::server {

namespace fs = std::filesystem;

namespace {

struct Point {
  double noise_m, noise_deg, latency_steps, skip_first_steps, ap70;
};

// The series of one plot: per method, the points that vary `x` alone, sorted by x.
LinePlot curves(const std::map<std::string, std::vector<Point>>& rows, bool latency) {
  LinePlot p;
  p.title = latency ? "AP@0.7 VS LATENCY" : "AP@0.7 VS PARTNER POSE NOISE";
  p.x_label = latency ? "latency, ms (100 ms steps)" : "pose noise sigma: m on x, y and deg on yaw";
  p.y_label = "AP@0.7";
  for (const auto& [method, points] : rows) {
    LineSeries s;
    s.name = method;
    // A latency sweep scores all its K on the frames of its largest K
    // (skip_first_steps > 0): its K = 0 row is that curve's origin, not the noise
    // curve's, whose rows skip nothing. Without such a row the plain origin serves both.
    bool latency_origin = false;
    for (const Point& q : points)
      latency_origin = latency_origin || (q.latency_steps == 0 && q.skip_first_steps > 0 &&
                                          q.noise_m == 0 && q.noise_deg == 0);
    std::vector<std::pair<double, double>> xy;
    for (const Point& q : points) {
      const bool no_noise = q.noise_m == 0 && q.noise_deg == 0;
      const bool on_curve =
          latency ? no_noise && (q.latency_steps > 0 || (q.skip_first_steps > 0) == latency_origin)
                  : q.latency_steps == 0 && q.skip_first_steps == 0 && q.noise_m == q.noise_deg;
      if (on_curve) xy.push_back({latency ? 100.0 * q.latency_steps : q.noise_m, q.ap70});
    }
    std::sort(xy.begin(), xy.end());
    for (const auto& [x, y] : xy) {
      s.x.push_back(x);
      s.y.push_back(y);
    }
    if (!s.x.empty()) p.series.push_back(s);
  }
  return p;
}

// The same curves as SVG: real text, and each method in its own colour (from the method
// table) with one of four markers, so ten methods stay apart.
SvgPlot as_svg(const LinePlot& p, bool latency) {
  SvgPlot s;
  s.title = latency ? "AP@0.7 against latency of the partners' data"
                    : "AP@0.7 against partner pose noise";
  s.x_label = p.x_label;
  s.y_label = p.y_label;
  for (const LineSeries& l : p.series) {
    SvgSeries v;
    v.name = l.name;
    v.x = l.x;
    v.y = l.y;
    const int i = model_method_index(l.name);
    v.colour = i < 0 ? -1 : i % 10;
    v.marker = i < 0 ? -1 : i % 4;
    s.series.push_back(std::move(v));
  }
  return s;
}

}  // namespace

std::vector<std::string> write_robustness_plots(const std::string& sweep_json,
                                                const std::string& out_dir) {
  const nlohmann::json all = read_eval_rows(sweep_json);
  std::map<std::string, std::vector<Point>> rows;  // by method
  for (const auto& [key, r] : all.items()) {
    if (!r.contains("method") || !r.contains("ap70") || !r.contains("perturbation"))
      throw Error(sweep_json, "row '" + key + "' lacks method, ap70 or perturbation");
    if (r["ap70"].is_null()) continue;  // undefined AP: no point to draw
    const auto& p = r["perturbation"];
    rows[r["method"].get<std::string>()].push_back(
        {p.value("pose_noise_m", 0.0), p.value("pose_noise_deg", 0.0),
         static_cast<double>(p.value("latency_steps", 0)),
         static_cast<double>(p.value("skip_first_steps", 0)), r["ap70"].get<double>()});
  }
  fs::create_directories(out_dir);
  std::vector<std::string> files;
  for (const bool latency : {false, true}) {
    const LinePlot plot = curves(rows, latency);
    if (plot.series.empty()) continue;
    files.push_back(
        (fs::path(out_dir) / (latency ? "robustness_latency.png" : "robustness_noise.png"))
            .string());
    write_png(files.back(), render_line_plot(plot));
    files.push_back(
        (fs::path(out_dir) / (latency ? "robustness_latency.svg" : "robustness_noise.svg"))
            .string());
    write_svg_plot(files.back(), as_svg(plot, latency));
  }
  if (files.empty()) throw Error(sweep_json, "no row on a noise or latency curve");
  return files;
}

}  // namespace coopsim::server
