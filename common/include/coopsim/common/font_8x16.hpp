#pragma once
// Coopsim's own 8 x 16 bitmap font (printable ASCII, upper and lower case, VGA-like
// two-pixel vertical strokes) for captions and legends a person reads at 1:1, where the
// 5 x 7 font of bitmap_font.hpp is too small. A character outside ' '..'~' draws as a
// hollow box, so a missing glyph is visible.
#include <array>
#include <cstdint>
#include <string>

#include "coopsim/common/image.hpp"

namespace coopsim {

constexpr int kFont16W = 8, kFont16H = 16;  // advance and line height in px at scale 1

// Draws `text` (one line) with the top-left corner of its first cell at (x, y), each
// font pixel `scale` x `scale` px; pixels outside the image are skipped.
void draw_text16(Image& img, int x, int y, const std::string& text, std::array<std::uint8_t, 3> rgb,
                 int scale = 1);
// Width in px of `text` at `scale`: kFont16W * scale per character.
int text16_width(const std::string& text, int scale = 1);

}  // namespace coopsim
