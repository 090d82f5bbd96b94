// The axis-aligned and round primitives of image.hpp (rectangles, discs, circles); the
// polygon ones live in raster.cpp.
#include <algorithm>
#include <cmath>

#include "coopsim/common/image.hpp"

namespace coopsim {

void fill_rect(Image& image, int x0, int y0, int x1, int y1, std::array<std::uint8_t, 3> rgb) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, image.width);
  y1 = std::min(y1, image.height);
  for (int y = y0; y < y1; ++y) {
    std::uint8_t* p = x0 < x1 ? image.at(x0, y) : nullptr;
    for (int x = x0; x < x1; ++x, p += image.channels)
      for (int c = 0; c < image.channels; ++c) p[c] = rgb[c];
  }
}

void fill_disc(Image& image, Vec2 centre, double radius_px, std::array<std::uint8_t, 3> rgb) {
  const int y0 = std::max(0, static_cast<int>(std::floor(centre.y - radius_px)));
  const int y1 = std::min(image.height - 1, static_cast<int>(std::ceil(centre.y + radius_px)));
  for (int y = y0; y <= y1; ++y) {
    const double dy = y + 0.5 - centre.y;
    if (dy * dy > radius_px * radius_px) continue;
    const double h = std::sqrt(radius_px * radius_px - dy * dy);
    // pixel x is inside when its centre x + 0.5 lies in [centre.x - h, centre.x + h]
    const int xa = std::max(0, static_cast<int>(std::ceil(centre.x - h - 0.5)));
    const int xb = std::min(image.width - 1, static_cast<int>(std::floor(centre.x + h - 0.5)));
    for (int x = xa; x <= xb; ++x) image.set(x, y, rgb);
  }
}

void draw_circle(Image& image, Vec2 centre, double radius_px, double width_px,
                 std::array<std::uint8_t, 3> rgb, double dash_px) {
  const double half_w = 0.5 * std::max(width_px, 1.0);
  const double inner = std::max(0.0, radius_px - half_w), outer = radius_px + half_w;
  // Rows that cross the ring's hole skip it: visit only the ring's two spans per row.
  const int y0 = std::max(0, static_cast<int>(std::floor(centre.y - outer)));
  const int y1 = std::min(image.height - 1, static_cast<int>(std::ceil(centre.y + outer)));
  for (int y = y0; y <= y1; ++y) {
    const double dy = y + 0.5 - centre.y;
    const double ho2 = outer * outer - dy * dy;
    if (ho2 < 0) continue;
    const double ho = std::sqrt(ho2);
    const double hi = inner * inner > dy * dy ? std::sqrt(inner * inner - dy * dy) : 0.0;
    const double spans[2][2] = {{centre.x - ho, centre.x - hi}, {centre.x + hi, centre.x + ho}};
    for (const auto& s : spans) {
      const int xa = std::max(0, static_cast<int>(std::floor(s[0])));
      const int xb = std::min(image.width - 1, static_cast<int>(std::ceil(s[1])));
      for (int x = xa; x <= xb; ++x) {
        const double dx = x + 0.5 - centre.x;
        const double d = std::hypot(dx, dy);
        if (d < inner || d > outer) continue;
        if (dash_px > 0) {
          const double arc = (std::atan2(dy, dx) + M_PI) * radius_px;
          if (static_cast<long>(std::floor(arc / dash_px)) % 2 != 0) continue;
        }
        image.set(x, y, rgb);
      }
    }
  }
}

}  // namespace coopsim
