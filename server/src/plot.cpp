#include "coopsim/server/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "coopsim/common/bitmap_font.hpp"
#include "coopsim/common/error.hpp"

namespace coopsim::server {

namespace {

constexpr Rgb kInk{30, 30, 30}, kGrid{225, 225, 225}, kPaper{255, 255, 255};
constexpr int kLeft = 70, kRight = 20, kTop = 40, kBottom = 60;

std::string tick_label(double v, double step) {
  char buf[32];
  const int decimals = step >= 1 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(step))));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

// The plot area and the value -> pixel mapping of both axes.
struct Frame {
  int x0, y0, x1, y1;  // pixel box of the plot area
  double xlo, xhi, ylo, yhi;
  double px(double x) const { return x0 + (x - xlo) / (xhi - xlo) * (x1 - x0); }
  double py(double y) const { return y1 - (y - ylo) / (yhi - ylo) * (y1 - y0); }
};

void draw_axes(Image& img, const Frame& f, const std::vector<double>& yt, const std::string& title,
               const std::string& y_label) {
  for (double t : yt) {
    const double y = f.py(t);
    draw_line(img, {double(f.x0), y}, {double(f.x1), y}, 1.0, kGrid);
    const std::string s = tick_label(t, yt.size() > 1 ? yt[1] - yt[0] : 1.0);
    draw_text(img, f.x0 - 6 - text_width(s, 1), static_cast<int>(y) - 3, s, 1, kInk);
  }
  draw_line(img, {double(f.x0), double(f.y0)}, {double(f.x0), double(f.y1)}, 1.5, kInk);
  draw_line(img, {double(f.x0), double(f.y1)}, {double(f.x1), double(f.y1)}, 1.5, kInk);
  draw_text(img, (img.width - text_width(title, 2)) / 2, 10, title, 2, kInk);
  draw_text(img, 6, f.y0 - 18, y_label, 1, kInk);
}

void draw_legend(Image& img, const Frame& f, const std::vector<std::string>& names) {
  int y = f.y0 + 6;
  int w = 0;
  for (const auto& n : names) w = std::max(w, text_width(n, 1));
  const int x = f.x1 - w - 30;
  if (names.empty()) return;
  // An opaque box, so the legend stays legible over data near the top right.
  const double bx0 = x - 6, bx1 = f.x1 - 4, by0 = y - 5, by1 = y + 14.0 * names.size() - 2;
  fill_polygon(img, {{bx0, by0}, {bx1, by0}, {bx1, by1}, {bx0, by1}}, kPaper);
  draw_polyline(img, {{bx0, by0}, {bx1, by0}, {bx1, by1}, {bx0, by1}, {bx0, by0}}, 1.0, kGrid);
  for (std::size_t i = 0; i < names.size(); ++i, y += 14) {
    fill_polygon(
        img,
        {{double(x), double(y)}, {x + 14.0, double(y)}, {x + 14.0, y + 7.0}, {double(x), y + 7.0}},
        series_colour(i));
    draw_text(img, x + 20, y, names[i], 1, kInk);
  }
}

void check_finite(const std::vector<double>& v, const std::string& title) {
  for (double x : v)
    if (!std::isfinite(x)) throw Error("plot '" + title + "'", "non-finite value");
}

}  // namespace

Rgb series_colour(std::size_t i) {
  static const Rgb palette[] = {{0, 114, 178}, {213, 94, 0},   {0, 158, 115},  {204, 121, 167},
                                {230, 159, 0}, {86, 180, 233}, {120, 120, 120}};
  return palette[i % (sizeof palette / sizeof palette[0])];
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) hi = lo + 1.0;
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::floor(lo / step) * step; t <= hi + step * 1e-9; t += step)
    ticks.push_back(t);
  if (ticks.back() < hi - step * 1e-9) ticks.push_back(ticks.back() + step);
  return ticks;
}

Image render_line_plot(const LinePlot& plot, int width_px, int height_px) {
  double xlo = INFINITY, xhi = -INFINITY, ylo = plot.y_from_zero ? 0.0 : INFINITY, yhi = -INFINITY;
  for (const auto& s : plot.series) {
    if (s.x.size() != s.y.size())
      throw Error("plot '" + plot.title + "'",
                  "series '" + s.name + "' has x and y of different lengths");
    check_finite(s.x, plot.title);
    check_finite(s.y, plot.title);
    for (double x : s.x) xlo = std::min(xlo, x), xhi = std::max(xhi, x);
    for (double y : s.y) ylo = std::min(ylo, y), yhi = std::max(yhi, y);
  }
  if (!std::isfinite(xlo)) xlo = 0, xhi = 1;
  if (!std::isfinite(yhi)) ylo = 0, yhi = 1;
  if (xhi <= xlo) xlo -= 0.5, xhi += 0.5;
  const std::vector<double> yt = nice_ticks(ylo, yhi), xt = nice_ticks(xlo, xhi);
  Image img(width_px, height_px, 3, 255);
  const Frame f{kLeft,      kTop,      width_px - kRight, height_px - kBottom,
                xt.front(), xt.back(), yt.front(),        yt.back()};
  draw_axes(img, f, yt, plot.title, plot.y_label);
  for (double t : xt) {
    const double x = f.px(t);
    draw_line(img, {x, double(f.y1)}, {x, f.y1 + 5.0}, 1.0, kInk);
    const std::string s = tick_label(t, xt.size() > 1 ? xt[1] - xt[0] : 1.0);
    draw_text(img, static_cast<int>(x) - text_width(s, 1) / 2, f.y1 + 9, s, 1, kInk);
  }
  draw_text(img, (f.x0 + f.x1 - text_width(plot.x_label, 1)) / 2, f.y1 + 28, plot.x_label, 1, kInk);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const LineSeries& s = plot.series[i];
    names.push_back(s.name);
    std::vector<Vec2> pts;
    for (std::size_t k = 0; k < s.x.size(); ++k) pts.push_back({f.px(s.x[k]), f.py(s.y[k])});
    if (pts.size() > 1) draw_polyline(img, pts, 2.0, series_colour(i));
    for (const Vec2& p : pts) fill_polygon(img, box_corners(p, 7, 7, 0), series_colour(i));
  }
  draw_legend(img, f, names);
  return img;
}

Image render_bar_plot(const BarPlot& plot, int width_px, int height_px) {
  if (plot.values.size() != plot.series.size())
    throw Error("plot '" + plot.title + "'", "one value row per series expected");
  double yhi = 0, ylo = 0;
  for (const auto& row : plot.values) {
    if (row.size() != plot.groups.size())
      throw Error("plot '" + plot.title + "'", "one value per group expected");
    check_finite(row, plot.title);
    for (double v : row) yhi = std::max(yhi, v), ylo = std::min(ylo, v);
  }
  const std::vector<double> yt = nice_ticks(ylo, yhi > ylo ? yhi : ylo + 1.0);
  Image img(width_px, height_px, 3, 255);
  const Frame f{kLeft, kTop, width_px - kRight, height_px - kBottom,
                0.0,   1.0,  yt.front(),        yt.back()};
  draw_axes(img, f, yt, plot.title, plot.y_label);
  const std::size_t g = std::max<std::size_t>(1, plot.groups.size());
  const double slot = double(f.x1 - f.x0) / g;
  const double bar = slot * 0.8 / std::max<std::size_t>(1, plot.series.size());
  for (std::size_t gi = 0; gi < plot.groups.size(); ++gi) {
    const double left = f.x0 + gi * slot + slot * 0.1;
    for (std::size_t si = 0; si < plot.series.size(); ++si) {
      const double x = left + si * bar, top = f.py(plot.values[si][gi]), base = f.py(0.0);
      fill_polygon(img, {{x, base}, {x + bar - 2, base}, {x + bar - 2, top}, {x, top}},
                   series_colour(si));
    }
    const std::string& label = plot.groups[gi];
    draw_text(img, static_cast<int>(f.x0 + (gi + 0.5) * slot) - text_width(label, 1) / 2, f.y1 + 9,
              label, 1, kInk);
  }
  draw_legend(img, f, plot.series);
  return img;
}

}  // namespace coopsim::server
