// issue 17's figure: every method's AP@0.7 against its bytes per message.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "coopsim/common/error.hpp"
#include "coopsim/common/method_names.hpp"
#include "coopsim/server/eval_sweep_plot.hpp"
#include "coopsim/server/svg_plot.hpp"
#include "eval_rows_file.hpp"

namespace coopsim::server {

namespace {

// The row's scenario set: "" for trained-scenario rows (no '@'), "@x" otherwise.
std::string key_set(const std::string& key) {
  const auto at = key.find('@');
  return at == std::string::npos ? "" : key.substr(at);
}

// A method's place in the one method table: its colour in every figure.
int method_colour(const std::string& m) {
  const int i = model_method_index(m);
  return i < 0 ? 9 : i % 10;
}

struct Point {
  double kb = 0, ap70 = 0;
  std::string label;
};

Point read_point(const nlohmann::json& r, const std::string& file, const std::string& key) {
  if (!r.is_object() || !r.contains("kb_per_message") || !r.contains("ap70") ||
      !r["kb_per_message"].is_number())
    throw Error(file, "row '" + key + "' lacks kb_per_message or ap70");
  Point p;
  p.kb = r["kb_per_message"].get<double>();
  p.ap70 = r["ap70"].is_number() ? r["ap70"].get<double>() : NAN;
  return p;
}

std::string method_of(const nlohmann::json& r, const std::string& key) {
  if (r.contains("method") && r["method"].is_string()) return r["method"].get<std::string>();
  return key.substr(0, key.find('@'));
}

}  // namespace

std::string write_methods_bytes_plot(const std::string& eval_json,
                                     const std::vector<std::string>& sweep_jsons,
                                     const std::string& out_dir, const std::string& key_suffix) {
  SvgPlot plot;
  plot.title = "AP@0.7 against bytes per message" +
               (key_suffix.empty() ? std::string(", held-out seeds of the trained scenarios")
                                   : ", " + key_suffix.substr(1));
  plot.x_label = "KB per message (mean over the messages sent, log scale)";
  plot.y_label = "AP@0.7";
  plot.log_x = true;
  plot.y_from_zero = false;  // the methods lie within ~0.3 of AP: show that range
  // Sweeps first (curves), so each method's default point lies on its own curve.
  std::map<std::string, SvgSeries> curves;
  for (const std::string& file : sweep_jsons) {
    const nlohmann::json rows = read_eval_rows(file);
    for (const auto& [key, r] : rows.items()) {
      if (key_set(key) != key_suffix) continue;
      const Point p = read_point(r, file, key);
      const nlohmann::json s = r.value("settings", nlohmann::json::object());
      if (s.value("wire_values", std::string("int8")) != "int8" || !std::isfinite(p.ap70) ||
          p.kb <= 0)
        continue;
      const std::string m = method_of(r, key);
      char label[48];
      if (s.contains("confidence_threshold"))
        std::snprintf(label, sizeof label, "t=%g", s["confidence_threshold"].get<double>());
      else
        std::snprintf(label, sizeof label, "r=%g", s.value("ratio", 1.0));
      SvgSeries& c = curves[m];
      c.colour = method_colour(m);
      c.marker = 0;
      c.name = m + (s.contains("confidence_threshold") ? " (threshold sweep)" : " (ratio sweep)");
      c.x.push_back(p.kb);
      c.y.push_back(p.ap70);
      c.point_labels.push_back(label);
    }
  }
  for (auto& [m, c] : curves) plot.series.push_back(std::move(c));
  const nlohmann::json rows = read_eval_rows(eval_json);
  for (const auto& [key, r] : rows.items()) {
    if (key_set(key) != key_suffix) continue;
    const Point p = read_point(r, eval_json, key);
    if (!std::isfinite(p.ap70)) continue;
    const std::string m = method_of(r, key);
    char value[64];
    std::snprintf(value, sizeof value, "%s (sends nothing): %.3f", m.c_str(), p.ap70);
    if (p.kb <= 0) {
      plot.hlines.push_back({value, p.ap70});
      continue;
    }
    SvgSeries s;
    s.name = m;
    s.connect = false;
    s.colour = method_colour(m);
    s.marker = 1 + static_cast<int>(plot.series.size() % 3);  // square, triangle, diamond
    s.x = {p.kb};
    s.y = {p.ap70};
    plot.series.push_back(std::move(s));
  }
  if (plot.series.empty()) throw Error(eval_json, "no row with bytes and a defined AP@0.7");
  std::filesystem::create_directories(out_dir);
  const std::string path = (std::filesystem::path(out_dir) / "ap70_vs_kb_methods.svg").string();
  write_svg_plot(path, plot);
  return path;
}

}  // namespace coopsim::server
