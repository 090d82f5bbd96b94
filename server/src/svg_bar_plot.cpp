// Grouped bar charts as SVG (svg_plot.hpp). The category labels are laid out so that
// none overlaps its neighbour: horizontal while the widest fits its group's slot, else
// rotated by 45 degrees, where neighbouring labels are parallel lines slot * sin 45
// apart (at least one line of text, since a slot is at least kMinSlotPx wide).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "coopsim/common/atomic_file.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/server/plot.hpp"
#include "coopsim/server/svg_plot.hpp"
#include "svg_util.hpp"

namespace coopsim::server {

namespace {

using svg::colour;
using svg::num;

void check(const SvgBarPlot& p) {
  const std::string where = "bar plot '" + p.title + "'";
  if (p.groups.empty()) throw Error(where, "no categories to draw");
  if (p.values.size() != p.series.size()) throw Error(where, "one row of values per series needed");
  for (std::size_t s = 0; s < p.values.size(); ++s) {
    if (p.values[s].size() != p.groups.size())
      throw Error(where, "series '" + p.series[s] + "': one value per category needed");
    for (const double v : p.values[s])
      if (!std::isfinite(v)) throw Error(where, "series '" + p.series[s] + "': non-finite value");
  }
}

}  // namespace

std::string render_svg_bar_plot(const SvgBarPlot& p) {
  check(p);
  const double n = static_cast<double>(p.groups.size());
  double label_w = 0, legend_w = 0;
  for (const auto& g : p.groups) label_w = std::max(label_w, svg::text_width(g, kLabelFontPx));
  for (const auto& s : p.series) legend_w = std::max(legend_w, svg::text_width(s, 13));

  const double top = 44, right = std::max(60.0, legend_w + 60);
  double pw = std::max(p.width_px - 80 - right, n * kMinSlotPx);
  double slot = pw / n;
  const bool rotate = label_w > slot - 6;
  const double s45 = std::sqrt(0.5);
  // A rotated label ends at its slot's centre and runs down-left: room on both sides.
  const double left = rotate ? std::max(80.0, label_w * s45 - slot / 2 + 16) : 80.0;
  const double label_h = rotate ? label_w * s45 + 14 : 18;
  const double bottom = 24 + label_h + (p.x_label.empty() ? 0 : 22);
  const double ph = std::max(220.0, p.height_px - top - bottom);
  const double width = left + pw + right, height = top + ph + bottom;

  double hi = 0, lo = 0;
  for (const auto& row : p.values)
    for (const double v : row) hi = std::max(hi, v), lo = std::min(lo, v);
  // Headroom for the value printed above the tallest bar.
  const std::vector<double> yt = nice_ticks(lo, hi > lo ? hi * 1.06 : lo + 1);
  lo = std::min(lo, yt.front()), hi = std::max(hi, yt.back());
  const auto Y = [&](double v) { return top + ph - (v - lo) / (hi - lo) * ph; };

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
    << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
    << "\" font-family=\"DejaVu Sans, Liberation Sans, Arial, sans-serif\" font-size=\"13\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << num(width / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\""
    << " font-weight=\"bold\">" << xml_escape(p.title) << "</text>\n";
  for (const double v : yt) {
    o << "<line x1=\"" << num(left) << "\" y1=\"" << num(Y(v)) << "\" x2=\"" << num(left + pw)
      << "\" y2=\"" << num(Y(v)) << "\" stroke=\"#dddddd\"/>\n"
      << "<text x=\"" << num(left - 8) << "\" y=\"" << num(Y(v) + 4) << "\" text-anchor=\"end\">"
      << svg::tick_text(v) << "</text>\n";
  }
  const double k = static_cast<double>(std::max<std::size_t>(1, p.series.size()));
  const double bar_w = slot * 0.8 / k;
  for (std::size_t g = 0; g < p.groups.size(); ++g) {
    const double x0 = left + slot * static_cast<double>(g), cx = x0 + slot / 2;
    for (std::size_t s = 0; s < p.series.size(); ++s) {
      const double v = p.values[s][g], x = x0 + slot * 0.1 + bar_w * static_cast<double>(s);
      const double y = Y(std::max(v, 0.0)), h = std::abs(Y(v) - Y(0));
      o << "<rect class=\"bar\" x=\"" << num(x) << "\" y=\"" << num(y) << "\" width=\""
        << num(bar_w) << "\" height=\"" << num(h) << "\" fill=\"" << colour(s) << "\"><title>"
        << xml_escape(p.series[s] + ", " + p.groups[g] + ": " + svg::tick_text(v))
        << "</title></rect>\n";
      const std::string t = svg::tick_text(v);
      if (p.value_labels && svg::text_width(t, 10) <= bar_w + 2)
        o << "<text class=\"value\" x=\"" << num(x + bar_w / 2) << "\" y=\"" << num(y - 4)
          << "\" text-anchor=\"middle\" font-size=\"10\" fill=\"#333333\">" << t << "</text>\n";
    }
    const double ly = top + ph + 16;
    o << "<text class=\"category\" x=\"" << num(cx) << "\" y=\"" << num(ly) << "\" font-size=\""
      << kLabelFontPx << "\"";
    if (rotate)
      o << " text-anchor=\"end\" transform=\"rotate(-45 " << num(cx) << " " << num(ly) << ")\"";
    else
      o << " text-anchor=\"middle\"";
    o << ">" << xml_escape(p.groups[g]) << "</text>\n";
  }
  o << "<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(pw)
    << "\" height=\"" << num(ph) << "\" fill=\"none\" stroke=\"#333333\"/>\n"
    << "<text transform=\"translate(18," << num(top + ph / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">" << xml_escape(p.y_label) << "</text>\n";
  if (!p.x_label.empty())
    o << "<text x=\"" << num(left + pw / 2) << "\" y=\"" << num(height - 12)
      << "\" text-anchor=\"middle\">" << xml_escape(p.x_label) << "</text>\n";
  for (std::size_t s = 0; s < p.series.size(); ++s) {
    const double lx = left + pw + 20, ly = top + 10 + 22.0 * static_cast<double>(s);
    o << "<rect x=\"" << num(lx) << "\" y=\"" << num(ly - 6) << "\" width=\"12\" height=\"12\""
      << " fill=\"" << colour(s) << "\"/>\n<text x=\"" << num(lx + 18) << "\" y=\"" << num(ly + 4)
      << "\">" << xml_escape(p.series[s]) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

void write_svg_bar_plot(const std::string& path, const SvgBarPlot& plot) {
  write_file_atomic(path, render_svg_bar_plot(plot));
}

}  // namespace coopsim::server
