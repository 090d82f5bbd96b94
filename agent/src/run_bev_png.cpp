#include "run_bev_png.hpp"

#include "coopsim/common/image.hpp"

namespace coopsim::agent {

namespace {
using Rgb = std::array<std::uint8_t, 3>;

Vec2 px(const BevGrid& g, double x_m, double y_m) {
  return {(x_m - g.x_min_m) / g.cell_m, (g.y_max_m - y_m) / g.cell_m};
}

void draw_box(Image& img, const BevGrid& g, const BevBox& b, Rgb rgb) {
  std::vector<Vec2> pts;
  for (const Vec2& c : bev_corners(b)) pts.push_back(px(g, c.x, c.y));
  pts.push_back(pts.front());
  draw_polyline(img, pts, 1.5, rgb);
  // A tick towards the heading so the yaw is readable.
  const Vec2 front{b.x_m + 0.5 * b.length_m * std::cos(b.yaw_rad),
                   b.y_m + 0.5 * b.length_m * std::sin(b.yaw_rad)};
  draw_line(img, px(g, b.x_m, b.y_m), px(g, front.x, front.y), 1.0, rgb);
}

void draw_cloud(Image& img, const BevGrid& g, const PointCloud& c, Rgb rgb) {
  for (size_t i = 0; i < c.size(); ++i) {
    const Vec2 p = px(g, c.x[i], c.y[i]);
    const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
    if (img.inside(x, y)) img.set(x, y, rgb);
  }
}
}  // namespace

void write_bev_png(const std::string& path, const BevPicture& pic) {
  const BevGrid& g = pic.grid;
  Image img(g.cols(), g.rows(), 3, 0);
  const Rgb seg_rgb[4] = {{0, 0, 0}, {40, 60, 140}, {70, 70, 70}, {200, 200, 200}};
  const int sr = pic.seg_grid.rows(), sc = pic.seg_grid.cols();
  if (pic.seg_labels.size() == static_cast<size_t>(sr) * sc) {
    for (int row = 0; row < sr; ++row)
      for (int col = 0; col < sc; ++col) {
        const std::uint8_t l = pic.seg_labels[static_cast<size_t>(row) * sc + col];
        if (l == 0 || l > 3) continue;
        const Vec2 c = pic.seg_grid.cell_centre(row, col);
        const Vec2 p = px(g, c.x, c.y);
        const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
        if (img.inside(x, y)) img.set(x, y, seg_rgb[l]);
      }
  }
  for (const PointCloud& c : pic.partner_clouds) draw_cloud(img, g, c, {255, 150, 30});
  if (pic.ego_cloud) draw_cloud(img, g, *pic.ego_cloud, {230, 230, 230});
  for (const server::GtBox& b : pic.gt)
    draw_box(img, g, b.box, b.visible ? Rgb{40, 220, 40} : Rgb{20, 100, 20});
  for (const BevBox& b : pic.predicted) draw_box(img, g, b, {240, 40, 40});
  write_png(path, img);
}

}  // namespace coopsim::agent
