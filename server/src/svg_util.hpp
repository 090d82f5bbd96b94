#pragma once
// The drawing pieces svg_plot.cpp and svg_bar_plot.cpp share: palette, number and tick
// formatting, markers.
#include <cstddef>
#include <string>

namespace coopsim::server::svg {

// Ten distinguishable colours (Tableau 10).
const char* colour(std::size_t i);
std::string num(double v);        // one decimal: coordinates
std::string tick_text(double v);  // a tick or value label, no trailing zeros
// Circle, square, triangle or diamond (i % 4) centred at (x, y).
std::string marker(std::size_t i, double x, double y, const char* fill);
// Estimated width of `text` at the label font (svg_plot.hpp's kLabelCharPx per char).
double text_width(const std::string& text, double font_px);

}  // namespace coopsim::server::svg
