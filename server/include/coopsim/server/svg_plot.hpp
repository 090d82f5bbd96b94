#pragma once
// Scatter / line plots as SVG: text is real text (the viewer's system sans-serif font),
// so tick labels, axis titles and legends stay legible at any size, and a browser or
// GitHub renders the file as it is. No plotting library needed. The x axis may be
// logarithmic (bytes per message span 0.1 KB for late fusion to 1.3 MB for early).
#include <string>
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
  int width_px = 940, height_px = 520;
};

// The SVG document. Error (naming the title) for mismatched lengths, non-finite values,
// x <= 0 on a log axis, or no points at all.
std::string render_svg_plot(const SvgPlot& plot);
// Writes it atomically to `path`.
void write_svg_plot(const std::string& path, const SvgPlot& plot);

// "&", "<", ">", quotes escaped for SVG/XML text and attributes.
std::string xml_escape(const std::string& text);

}  // namespace coopsim::server
