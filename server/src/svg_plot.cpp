#include "coopsim/server/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "coopsim/common/atomic_file.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/server/plot.hpp"
#include "svg_util.hpp"

namespace coopsim::server {

namespace svg {

// Ten distinguishable colours (Tableau 10); markers cycle too, so series stay apart in
// grey print and for colour-blind readers.
const char* colour(std::size_t i) {
  static const char* palette[] = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f",
                                  "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#555555"};
  return palette[i % 10];
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

std::string tick_text(double v) {
  char b[32];
  if (std::abs(v) >= 1000 || (std::abs(v) < 0.01 && v != 0))
    std::snprintf(b, sizeof b, "%g", v);
  else
    std::snprintf(b, sizeof b, "%.10g", std::round(v * 1000.0) / 1000.0);
  return b;
}

std::string marker(std::size_t i, double x, double y, const char* fill) {
  const std::string f = std::string(" fill=\"") + fill + "\" stroke=\"white\" stroke-width=\"1\"";
  switch (i % 4) {
    case 0:
      return "<circle cx=\"" + num(x) + "\" cy=\"" + num(y) + "\" r=\"5\"" + f + "/>";
    case 1:
      return "<rect x=\"" + num(x - 4.5) + "\" y=\"" + num(y - 4.5) +
             "\" width=\"9\" height=\"9\"" + f + "/>";
    case 2:
      return "<path d=\"M" + num(x) + " " + num(y - 6) + " L" + num(x + 5.5) + " " + num(y + 4) +
             " L" + num(x - 5.5) + " " + num(y + 4) + " Z\"" + f + "/>";
    default:
      return "<path d=\"M" + num(x) + " " + num(y - 6) + " L" + num(x + 6) + " " + num(y) + " L" +
             num(x) + " " + num(y + 6) + " L" + num(x - 6) + " " + num(y) + " Z\"" + f + "/>";
  }
}

double text_width(const std::string& text, double font_px) {
  std::size_t chars = 0;
  for (const unsigned char c : text) chars += (c & 0xC0) != 0x80;  // UTF-8 code points
  return static_cast<double>(chars) * kLabelCharPx * font_px / kLabelFontPx;
}

}  // namespace svg

namespace {

using svg::colour;
using svg::marker;
using svg::num;
using svg::tick_text;

// Decades covering [lo, hi] on a log axis, with 2 and 5 between them.
std::vector<double> log_ticks(double lo, double hi, std::vector<double>& minor) {
  std::vector<double> major;
  for (int e = static_cast<int>(std::floor(std::log10(lo)));
       e <= static_cast<int>(std::ceil(std::log10(hi))); ++e) {
    const double d = std::pow(10.0, e);
    major.push_back(d);
    minor.push_back(2 * d);
    minor.push_back(5 * d);
  }
  return major;
}

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string render_svg_plot(const SvgPlot& p) {
  const std::string where = "plot '" + p.title + "'";
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (const SvgSeries& s : p.series) {
    if (s.x.size() != s.y.size())
      throw Error(where, "series '" + s.name + "': x and y lengths differ");
    if (!s.point_labels.empty() && s.point_labels.size() != s.x.size())
      throw Error(where, "series '" + s.name + "': one point label per point needed");
    if (s.y_lo.size() != s.y_hi.size() || (!s.y_lo.empty() && s.y_lo.size() != s.x.size()))
      throw Error(where, "series '" + s.name + "': one whisker (y_lo, y_hi) per point needed");
    for (std::size_t i = 0; i < s.y_lo.size(); ++i) {
      if (!std::isfinite(s.y_lo[i]) || !std::isfinite(s.y_hi[i]))
        throw Error(where, "series '" + s.name + "': non-finite whisker");
      y_lo = std::min(y_lo, s.y_lo[i]), y_hi = std::max(y_hi, s.y_hi[i]);
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]))
        throw Error(where, "series '" + s.name + "': non-finite value");
      if (p.log_x && s.x[i] <= 0)
        throw Error(where, "series '" + s.name + "': x <= 0 on a logarithmic axis");
      x_lo = std::min(x_lo, s.x[i]), x_hi = std::max(x_hi, s.x[i]);
      y_lo = std::min(y_lo, s.y[i]), y_hi = std::max(y_hi, s.y[i]);
    }
  }
  if (!std::isfinite(x_lo)) throw Error(where, "no points to draw");
  for (const SvgHLine& h : p.hlines) {
    if (!std::isfinite(h.y)) throw Error(where, "line '" + h.name + "': non-finite value");
    y_lo = std::min(y_lo, h.y), y_hi = std::max(y_hi, h.y);
  }
  if (p.y_from_zero) y_lo = std::min(0.0, y_lo);

  // Axes: log x over whole decades; linear axes over nice ticks.
  std::vector<double> xt, xminor;
  if (!p.x_ticks.empty()) {
    for (const auto& [x, text] : p.x_ticks) {
      if (!std::isfinite(x)) throw Error(where, "tick '" + text + "': non-finite x");
      xt.push_back(x);
      x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
    }
    if (x_hi - x_lo > 0) {  // a margin of half a step either side
      const double pad = 0.5 * (x_hi - x_lo) / std::max<double>(1, xt.size() - 1);
      x_lo -= pad, x_hi += pad;
    } else {
      x_lo -= 0.5, x_hi += 0.5;
    }
  } else if (p.log_x) {
    xt = log_ticks(x_lo, x_hi, xminor);
    x_lo = xt.front(), x_hi = xt.back();
  } else {
    xt = nice_ticks(x_lo, x_hi);
    x_lo = std::min(x_lo, xt.front()), x_hi = std::max(x_hi, xt.back());
  }
  const std::vector<double> yt = nice_ticks(y_lo, y_hi);
  y_lo = std::min(y_lo, yt.front()), y_hi = std::max(y_hi, yt.back());
  if (!(x_hi > x_lo)) x_hi = x_lo + 1;
  if (!(y_hi > y_lo)) y_hi = y_lo + 1;

  const double left = 70, right = 270, top = 44, bottom = 62;  // legend on the right
  // Room for every legend entry (22 px each) next to the plot, and for its longest name
  // (the picture grows wider; the plot keeps its width).
  const int height_px =
      std::max(p.height_px, static_cast<int>(top + bottom + 20 + 22.0 * p.series.size()));
  double legend_w = 0;
  for (const SvgSeries& s : p.series) legend_w = std::max(legend_w, svg::text_width(s.name, 13));
  const int width_px = p.width_px + static_cast<int>(std::max(0.0, legend_w + 52 - right));
  const double pw = p.width_px - left - right, ph = height_px - top - bottom;
  const auto X = [&](double x) {
    const double u =
        p.log_x ? (std::log10(x) - std::log10(x_lo)) / (std::log10(x_hi) - std::log10(x_lo))
                : (x - x_lo) / (x_hi - x_lo);
    return left + u * pw;
  };
  const auto Y = [&](double y) { return top + ph - (y - y_lo) / (y_hi - y_lo) * ph; };

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_px << "\" height=\""
    << height_px << "\" viewBox=\"0 0 " << width_px << " " << height_px
    << "\" font-family=\"DejaVu Sans, Liberation Sans, Arial, sans-serif\" font-size=\"13\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << num(width_px / 2.0) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\""
    << " font-weight=\"bold\">" << xml_escape(p.title) << "</text>\n";
  // Grid and ticks.
  for (double v : xminor)
    if (v > x_lo && v < x_hi)
      o << "<line x1=\"" << num(X(v)) << "\" y1=\"" << num(top) << "\" x2=\"" << num(X(v))
        << "\" y2=\"" << num(top + ph) << "\" stroke=\"#eeeeee\"/>\n";
  double last_tick_end = -INFINITY;  // named ticks: skip one that would overlap
  for (std::size_t k = 0; k < xt.size(); ++k) {
    const double v = xt[k];
    if (v < x_lo || v > x_hi) continue;
    o << "<line x1=\"" << num(X(v)) << "\" y1=\"" << num(top) << "\" x2=\"" << num(X(v))
      << "\" y2=\"" << num(top + ph) << "\" stroke=\"#dddddd\"/>\n";
    const std::string text = p.x_ticks.empty() ? tick_text(v) : xml_escape(p.x_ticks[k].second);
    const double half = 0.5 * svg::text_width(p.x_ticks.empty() ? text : p.x_ticks[k].second, 13);
    if (X(v) - half < last_tick_end + 6) continue;
    last_tick_end = X(v) + half;
    o << "<text x=\"" << num(X(v)) << "\" y=\"" << num(top + ph + 18)
      << "\" text-anchor=\"middle\">" << text << "</text>\n";
  }
  for (double v : yt) {
    if (v < y_lo || v > y_hi) continue;
    o << "<line x1=\"" << num(left) << "\" y1=\"" << num(Y(v)) << "\" x2=\"" << num(left + pw)
      << "\" y2=\"" << num(Y(v)) << "\" stroke=\"#dddddd\"/>\n"
      << "<text x=\"" << num(left - 8) << "\" y=\"" << num(Y(v) + 4) << "\" text-anchor=\"end\">"
      << tick_text(v) << "</text>\n";
  }
  o << "<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(pw)
    << "\" height=\"" << num(ph) << "\" fill=\"none\" stroke=\"#333333\"/>\n"
    << "<text x=\"" << num(left + pw / 2) << "\" y=\"" << num(height_px - 16)
    << "\" text-anchor=\"middle\">" << xml_escape(p.x_label) << "</text>\n"
    << "<text transform=\"translate(18," << num(top + ph / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">" << xml_escape(p.y_label) << "</text>\n";
  for (const SvgHLine& h : p.hlines)
    o << "<line x1=\"" << num(left) << "\" y1=\"" << num(Y(h.y)) << "\" x2=\"" << num(left + pw)
      << "\" y2=\"" << num(Y(h.y)) << "\" stroke=\"#777777\" stroke-dasharray=\"6 4\"/>\n"
      << "<text x=\"" << num(left + 6) << "\" y=\"" << num(Y(h.y) - 5)
      << "\" font-size=\"11\" fill=\"#555555\">" << xml_escape(h.name) << "</text>\n";
  // Series: curve, markers, point labels; then the legend.
  for (std::size_t n = 0; n < p.series.size(); ++n) {
    const SvgSeries& s = p.series[n];
    const std::size_t i = s.colour >= 0 ? static_cast<std::size_t>(s.colour) : n;
    const std::size_t shape = s.marker >= 0 ? static_cast<std::size_t>(s.marker) : n;
    std::vector<std::size_t> order(s.x.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
    // One polyline per stretch without a gap wider than max_x_gap.
    for (std::size_t a = 0; s.connect && a + 1 < order.size();) {
      std::size_t b = a + 1;
      while (b < order.size() &&
             (s.max_x_gap <= 0 || s.x[order[b]] - s.x[order[b - 1]] <= s.max_x_gap))
        ++b;
      if (b - a > 1) {
        o << "<polyline fill=\"none\" stroke=\"" << colour(i) << "\" stroke-width=\"2\" points=\"";
        for (std::size_t k = a; k < b; ++k)
          o << num(X(s.x[order[k]])) << "," << num(Y(s.y[order[k]])) << " ";
        o << "\"/>\n";
      }
      a = b;
    }
    for (std::size_t k = 0; k < s.y_lo.size(); ++k)
      o << "<line class=\"whisker\" x1=\"" << num(X(s.x[k])) << "\" y1=\"" << num(Y(s.y_lo[k]))
        << "\" x2=\"" << num(X(s.x[k])) << "\" y2=\"" << num(Y(s.y_hi[k])) << "\" stroke=\""
        << colour(i) << "\" stroke-width=\"1.5\"/>\n";
    for (std::size_t k : order) {
      if (s.markers || !s.connect || order.size() == 1)
        o << marker(shape, X(s.x[k]), Y(s.y[k]), colour(i)) << "\n";
      if (!s.point_labels.empty() && !s.point_labels[k].empty())
        o << "<text x=\"" << num(X(s.x[k]) + 7) << "\" y=\"" << num(Y(s.y[k]) - 7)
          << "\" font-size=\"11\" fill=\"" << colour(i) << "\">" << xml_escape(s.point_labels[k])
          << "</text>\n";
    }
    const double ly = top + 10 + 22.0 * static_cast<double>(n), lx = left + pw + 24;
    if (s.connect)
      o << "<line x1=\"" << num(lx - 10) << "\" y1=\"" << num(ly) << "\" x2=\"" << num(lx + 10)
        << "\" y2=\"" << num(ly) << "\" stroke=\"" << colour(i) << "\" stroke-width=\"2\"/>\n";
    if (s.markers || !s.connect) o << marker(shape, lx, ly, colour(i)) << "\n";
    o << "<text x=\"" << num(lx + 18) << "\" y=\"" << num(ly + 4) << "\">" << xml_escape(s.name)
      << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

void write_svg_plot(const std::string& path, const SvgPlot& plot) {
  write_file_atomic(path, render_svg_plot(plot));
}

}  // namespace coopsim::server
