#include <algorithm>
#include <cmath>

#include "coopsim/common/image.hpp"

namespace coopsim {

Image::Image(int w, int h, int c, std::uint8_t fill)
    : width(w), height(h), channels(c), data(static_cast<size_t>(w) * h * c, fill) {}

void Image::set(int x, int y, std::array<std::uint8_t, 3> rgb) {
  if (!inside(x, y)) return;
  std::uint8_t* p = at(x, y);
  if (channels == 1) {
    p[0] = rgb[0];
  } else {
    p[0] = rgb[0];
    p[1] = rgb[1];
    p[2] = rgb[2];
  }
}

void fill_polygon(Image& image, const std::vector<Vec2>& pts, std::array<std::uint8_t, 3> rgb) {
  if (pts.size() < 3) return;
  double ymin = pts[0].y, ymax = pts[0].y;
  for (const auto& p : pts) {
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
  }
  const int y0 = std::max(0, static_cast<int>(std::floor(ymin)));
  const int y1 = std::min(image.height - 1, static_cast<int>(std::ceil(ymax)));
  std::vector<double> xs;
  for (int y = y0; y <= y1; ++y) {
    const double yc = y + 0.5;  // sample at pixel centres
    xs.clear();
    for (size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
      const Vec2 a = pts[j], b = pts[i];
      if ((a.y <= yc && b.y > yc) || (b.y <= yc && a.y > yc)) {
        xs.push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
      }
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      // pixel i is inside when its centre i+0.5 lies in [xs[k], xs[k+1])
      const int xa = std::max(0, static_cast<int>(std::ceil(xs[k] - 0.5)));
      const int xb = std::min(image.width - 1, static_cast<int>(std::ceil(xs[k + 1] - 0.5)) - 1);
      for (int x = xa; x <= xb; ++x) image.set(x, y, rgb);
    }
  }
}

std::vector<Vec2> box_corners(Vec2 c, double length, double width, double yaw_rad) {
  const double ca = std::cos(yaw_rad), sa = std::sin(yaw_rad);
  const double hl = 0.5 * length, hw = 0.5 * width;
  const double dx[4] = {hl, -hl, -hl, hl}, dy[4] = {hw, hw, -hw, -hw};
  std::vector<Vec2> out(4);
  for (int i = 0; i < 4; ++i) out[i] = {c.x + ca * dx[i] - sa * dy[i], c.y + sa * dx[i] + ca * dy[i]};
  return out;
}

void draw_line(Image& image, Vec2 a, Vec2 b, double width_px, std::array<std::uint8_t, 3> rgb) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len = std::hypot(dx, dy);
  const double w = std::max(width_px, 1.0);
  if (len < 1e-9) {
    fill_polygon(image, box_corners(a, w, w, 0.0), rgb);
    return;
  }
  // Extend by half a width at each end so joined segments of a polyline overlap.
  const Vec2 mid{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
  fill_polygon(image, box_corners(mid, len + w, w, std::atan2(dy, dx)), rgb);
}

void draw_polyline(Image& image, const std::vector<Vec2>& pts, double width_px,
                   std::array<std::uint8_t, 3> rgb) {
  for (size_t i = 1; i < pts.size(); ++i) draw_line(image, pts[i - 1], pts[i], width_px, rgb);
}

}  // namespace coopsim
