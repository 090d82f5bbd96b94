#include "coopsim/server/eval_sweep_plot.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "coopsim/common/error.hpp"
#include "coopsim/common/image.hpp"
#include "coopsim/server/plot.hpp"
#include "eval_rows_file.hpp"

namespace coopsim::server {

std::string write_sweep_plot(const std::string& sweep_json, const std::string& out_dir) {
  const nlohmann::json all = read_eval_rows(sweep_json);
  // series name -> (KB, AP) points
  std::map<std::string, std::vector<std::pair<double, double>>> points;
  for (const auto& [key, r] : all.items()) {
    if (!r.is_object() || !r.contains("kb_per_message") || !r.contains("ap50") ||
        !r.contains("ap70"))
      throw Error(sweep_json, "row '" + key + "' lacks kb_per_message, ap50 or ap70");
    std::string values = "int8";
    if (r.contains("settings") && r["settings"].contains("wire_values"))
      values = r["settings"]["wire_values"].get<std::string>();
    const double kb = r["kb_per_message"].get<double>();
    for (const char* ap : {"ap70", "ap50"}) {
      if (r[ap].is_null()) continue;  // undefined AP: no point to draw
      const std::string name = std::string(ap[2] == '7' ? "AP@0.7" : "AP@0.5") + " " + values;
      points[name].push_back({kb, r[ap].get<double>()});
    }
  }
  LinePlot plot;
  plot.title = "CORE AP VS BYTES PER MESSAGE";
  plot.x_label = "KB per message (mean over the messages sent)";
  plot.y_label = "AP";
  for (auto& [name, xy] : points) {
    std::sort(xy.begin(), xy.end());
    LineSeries s;
    s.name = name;
    for (const auto& [x, y] : xy) {
      s.x.push_back(x);
      s.y.push_back(y);
    }
    plot.series.push_back(std::move(s));
  }
  if (plot.series.empty()) throw Error(sweep_json, "no row with a defined AP");
  std::filesystem::create_directories(out_dir);
  const std::string png = (std::filesystem::path(out_dir) / "ap_vs_kb.png").string();
  write_png(png, render_line_plot(plot));
  return png;
}

}  // namespace coopsim::server
