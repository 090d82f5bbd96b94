#pragma once
// Small line and bar plots drawn into a common Image: axes with "nice" 1-2-5 ticks,
// tick labels, axis titles and a legend, text in a built-in 5 x 7 bitmap font. For
// reports, where a PNG must be written without any plotting library.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/common/image.hpp"

namespace coopsim::server {

using Rgb = std::array<std::uint8_t, 3>;

// The colours series get in order (colour-blind safe Okabe-Ito palette).
Rgb series_colour(std::size_t index);

struct LineSeries {
  std::string name;
  std::vector<double> x, y;  // same length; drawn in the given order, with markers
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<LineSeries> series;
  bool y_from_zero = true;  // AP and bytes read better with a zero baseline
};

struct BarPlot {
  std::string title, y_label;
  std::vector<std::string> groups;          // x categories
  std::vector<std::string> series;          // one bar per series in each group
  std::vector<std::vector<double>> values;  // [series][group]
};

// Ticks covering [lo, hi] at a 1, 2 or 5 x 10^k step, about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

// Error (naming the plot title) for mismatched lengths or non-finite values.
Image render_line_plot(const LinePlot& plot, int width_px = 720, int height_px = 440);
Image render_bar_plot(const BarPlot& plot, int width_px = 720, int height_px = 440);

}  // namespace coopsim::server
