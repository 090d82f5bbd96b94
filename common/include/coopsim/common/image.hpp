#pragma once
// A small 8-bit raster with PNG I/O and the few drawing primitives that BEV pictures
// and segmentation masks need (filled polygons, thick lines, rotated boxes, rectangles,
// discs and dashed circles).
// Coordinates are pixel units, x to the right, y down; pixel (i, j) covers
// [i, i+1) x [j, j+1) and is filled when its centre is inside the shape.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/common/geometry.hpp"

namespace coopsim {

struct Image {
  int width = 0, height = 0, channels = 1;  // 1 = gray, 3 = RGB
  std::vector<std::uint8_t> data;           // row-major, interleaved channels

  Image() = default;
  Image(int w, int h, int c, std::uint8_t fill = 0);

  std::uint8_t* at(int x, int y) { return &data[(static_cast<size_t>(y) * width + x) * channels]; }
  const std::uint8_t* at(int x, int y) const {
    return &data[(static_cast<size_t>(y) * width + x) * channels];
  }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  void set(int x, int y, std::array<std::uint8_t, 3> rgb);
};

// PNG (8-bit gray or RGB). write_png throws coopsim::Error naming the path.
void write_png(const std::string& path, const Image& image);
// Reads 8-bit gray/gray+alpha/RGB/RGBA non-interlaced PNGs (enough for our own
// files and goldens); alpha is dropped.
Image read_png(const std::string& path);

// Fills a polygon (even-odd rule, any shape incl. non-convex) with colour.
void fill_polygon(Image& image, const std::vector<Vec2>& pts, std::array<std::uint8_t, 3> rgb);
// A line segment of the given width in pixels (a filled quad plus round-ish ends).
void draw_line(Image& image, Vec2 a, Vec2 b, double width_px, std::array<std::uint8_t, 3> rgb);
void draw_polyline(Image& image, const std::vector<Vec2>& pts, double width_px,
                   std::array<std::uint8_t, 3> rgb);
// An axis-aligned rectangle [x0, x1) x [y0, y1), clipped to the image.
void fill_rect(Image& image, int x0, int y0, int x1, int y1, std::array<std::uint8_t, 3> rgb);
// A filled disc: every pixel whose centre lies within radius_px of `centre`.
void fill_disc(Image& image, Vec2 centre, double radius_px, std::array<std::uint8_t, 3> rgb);
// A circle of the given line width: pixels whose centre lies within width_px / 2 of the
// radius. dash_px > 0 draws dashes of that arc length with gaps as long; only the part
// inside the image is visited, so a circle much larger than the image costs its area.
void draw_circle(Image& image, Vec2 centre, double radius_px, double width_px,
                 std::array<std::uint8_t, 3> rgb, double dash_px = 0.0);
// Corners of a rotated rectangle (centre, length along `yaw_rad` measured from +x).
std::vector<Vec2> box_corners(Vec2 centre, double length, double width, double yaw_rad);

}  // namespace coopsim
