#pragma once
// Scatter / line plots and grouped bar charts as SVG: text is real text (the viewer's
// system sans-serif font), so tick labels, axis titles and legends stay legible at any
// size, and a browser or GitHub renders the file as it is. No plotting library needed.
// The x axis may be logarithmic (bytes per message span 0.1 KB for late fusion to 1.3 MB
// for early). Used by eval's figures, `coopsim report` and the benchmark trend plots.
#include <string>
#include <utility>
#include <vector>

namespace coopsim::server {

struct SvgSeries {
  std::string name;          // legend entry (escaped on output)
  std::vector<double> x, y;  // same length
  bool connect = true;       // a curve through the points, in x order; false: markers only
  // Text next to each point (same length as x or empty), e.g. a curve's ratio values.
  std::vector<std::string> point_labels;
  // Palette index (0-9) and marker (0 circle, 1 square, 2 triangle, 3 diamond); -1: by the
  // series' position. A method's curve and its point can so share a colour.
  int colour = -1, marker = -1;
  bool markers = true;  // false: the curve alone (a series over hundreds of steps)
  // A vertical whisker from y_lo to y_hi at each point (same length as x or empty), e.g.
  // the range of a benchmark's repetitions.
  std::vector<double> y_lo, y_hi;
  // > 0: the curve breaks where neighbouring x are further apart (a night without the
  // value stays a gap instead of a straight line across it).
  double max_x_gap = 0;
};

// A dashed horizontal reference, e.g. a method that sends nothing (no x on a log axis).
struct SvgHLine {
  std::string name;
  double y = 0;
};

struct SvgPlot {
  std::string title, x_label, y_label;
  std::vector<SvgSeries> series;
  std::vector<SvgHLine> hlines;
  bool log_x = false;       // x must be > 0 then
  bool y_from_zero = true;  // AP reads better with a zero baseline
  // Named x ticks (x, text) instead of numeric ones, e.g. nights by date; thinned so
  // that no two tick texts overlap.
  std::vector<std::pair<double, std::string>> x_ticks;
  int width_px = 940, height_px = 520;  // the height grows when the legend needs it
};

// Grouped bars: one group per category on x, one bar per series in each group. Long
// category labels (pipeline stage names) are drawn rotated by 45 degrees, with the
// groups at least kMinSlotPx apart, so no two labels overlap; the picture grows (width
// for many groups, height for long labels) instead of cutting them.
struct SvgBarPlot {
  std::string title, x_label, y_label;
  std::vector<std::string> groups;          // categories on x
  std::vector<std::string> series;          // legend entries
  std::vector<std::vector<double>> values;  // [series][group], finite
  bool value_labels = true;                 // the value above each bar where it fits
  int width_px = 940, height_px = 520;      // at least this
};

// What the label layout assumes of the font: 12 px text whose characters are at most
// kLabelCharPx wide on average (DejaVu Sans: about 0.6 em).
constexpr double kLabelFontPx = 12, kLabelCharPx = 7.8, kMinSlotPx = 26;

// Error (naming the title) for no groups, mismatched lengths or non-finite values.
std::string render_svg_bar_plot(const SvgBarPlot& plot);
void write_svg_bar_plot(const std::string& path, const SvgBarPlot& plot);

// The SVG document. Error (naming the title) for mismatched lengths, non-finite values,
// x <= 0 on a log axis, or no points at all.
std::string render_svg_plot(const SvgPlot& plot);
// Writes it atomically to `path`.
void write_svg_plot(const std::string& path, const SvgPlot& plot);

// "&", "<", ">", quotes escaped for SVG/XML text and attributes.
std::string xml_escape(const std::string& text);

}  // namespace coopsim::server
