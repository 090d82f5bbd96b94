#pragma once
// A tiny built-in 5 x 7 bitmap font for plot labels and BEV legends (upper case; lower case is
// drawn as upper case). Unknown characters draw as a hollow box, so a missing glyph is visible.
#include <array>
#include <cstdint>
#include <string>

#include "coopsim/common/image.hpp"

namespace coopsim {

constexpr int kGlyphW = 5, kGlyphH = 7;

// Draws `text` with its top-left corner at (x, y), each font pixel `scale` px wide.
void draw_text(Image& img, int x, int y, const std::string& text, int scale,
               std::array<std::uint8_t, 3> rgb);
// Width in px of `text` at `scale` (one blank column between glyphs).
int text_width(const std::string& text, int scale);

}  // namespace coopsim
