#pragma once
// A small 8-bit raster with PNG I/O and the few drawing primitives that BEV pictures
// and segmentation masks need (filled polygons, thick lines, rotated boxes).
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
// Corners of a rotated rectangle (centre, length along `yaw_rad` measured from +x).
std::vector<Vec2> box_corners(Vec2 centre, double length, double width, double yaw_rad);

}  // namespace coopsim
