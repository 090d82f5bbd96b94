#include <cmath>

#include "coopsim/common/bitmap_font.hpp"
#include "coopsim/jobs/bev_picture.hpp"

namespace coopsim::jobs {

namespace {
// Colours of everything that is not a partner; bev_partner_colour avoids all of them.
constexpr Rgb kEgo{235, 235, 235}, kGt{40, 220, 40}, kGtHidden{20, 100, 20}, kPred{240, 40, 40},
    kText{200, 200, 200}, kStrip{16, 16, 16};
// Faint underlay (index = label: none, vehicle, road, lane): dark enough that every
// point colour stays readable on top of it.
constexpr Rgb kSeg[4] = {{0, 0, 0}, {30, 40, 100}, {45, 45, 45}, {90, 90, 90}};
constexpr Rgb kPartners[7] = {{255, 150, 30},  {40, 200, 230}, {230, 60, 200}, {240, 230, 40},
                              {150, 100, 255}, {0, 150, 130},  {255, 190, 200}};
constexpr int kSwatchPx = 7, kRowPx = 11, kPadPx = 4;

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

// Points outside the BEV area are not drawn: they would land in the legend strip.
void draw_cloud(Image& img, const BevGrid& g, const PointCloud& c, Rgb rgb) {
  for (size_t i = 0; i < c.size(); ++i) {
    const Vec2 p = px(g, c.x[i], c.y[i]);
    if (p.x < 0 || p.y < 0) continue;
    const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
    if (x < g.cols() && y < g.rows()) img.set(x, y, rgb);
  }
}

struct LegendEntry {
  std::string label;
  Rgb rgb;
};

std::vector<LegendEntry> legend_entries(const BevPicture& pic) {
  std::vector<LegendEntry> e = {{"ego " + pic.ego_id, kEgo}};
  for (size_t i = 0; i < pic.partners.size(); ++i)
    e.push_back({pic.partners[i].sender, bev_partner_colour(i)});
  e.push_back({"gt", kGt});
  e.push_back({"gt unseen", kGtHidden});
  e.push_back({"pred", kPred});
  e.push_back({"road", kSeg[2]});
  e.push_back({"lane", kSeg[3]});
  e.push_back({"veh", kSeg[1]});
  return e;
}

// Entries laid out left to right, wrapping to a new row when the width is used up;
// returns the strip height and, when `img` is given, draws at y0.
int layout_legend(const std::vector<LegendEntry>& entries, int width_px, Image* img, int y0) {
  int x = kPadPx, row = 0;
  for (const LegendEntry& e : entries) {
    const int w = kSwatchPx + 3 + text_width(e.label, 1) + 2 * kPadPx;
    if (x > kPadPx && x + w > width_px) {
      x = kPadPx;
      ++row;
    }
    if (img) {
      const int y = y0 + kPadPx + row * kRowPx;
      for (int dy = 0; dy < kSwatchPx; ++dy)
        for (int dx = 0; dx < kSwatchPx; ++dx)
          if (img->inside(x + dx, y + dy)) img->set(x + dx, y + dy, e.rgb);
      draw_text(*img, x + kSwatchPx + 3, y, e.label, 1, kText);
    }
    x += w;
  }
  return 2 * kPadPx + (row + 1) * kRowPx;
}
}  // namespace

Rgb bev_partner_colour(size_t partner_index) {
  return kPartners[partner_index % 7];
}

Image render_bev(const BevPicture& pic) {
  const BevGrid& g = pic.grid;
  const std::vector<LegendEntry> legend = legend_entries(pic);
  const int strip_px = layout_legend(legend, g.cols(), nullptr, 0);
  Image img(g.cols(), g.rows() + strip_px, 3, 0);
  const int sr = pic.seg_grid.rows(), sc = pic.seg_grid.cols();
  if (pic.seg_labels.size() == static_cast<size_t>(sr) * sc) {
    for (int row = 0; row < sr; ++row)
      for (int col = 0; col < sc; ++col) {
        const std::uint8_t l = pic.seg_labels[static_cast<size_t>(row) * sc + col];
        if (l == 0 || l > 3) continue;
        const Vec2 c = pic.seg_grid.cell_centre(row, col);
        const Vec2 p = px(g, c.x, c.y);
        const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
        if (p.x >= 0 && p.y >= 0 && x < g.cols() && y < g.rows()) img.set(x, y, kSeg[l]);
      }
  }
  for (size_t i = 0; i < pic.partners.size(); ++i)
    draw_cloud(img, g, pic.partners[i].cloud, bev_partner_colour(i));
  if (pic.ego_cloud) draw_cloud(img, g, *pic.ego_cloud, kEgo);
  for (const server::GtBox& b : pic.gt) draw_box(img, g, b.box, b.visible ? kGt : kGtHidden);
  for (const BevBox& b : pic.predicted) draw_box(img, g, b, kPred);
  // The strip last: a box at the lower edge may have drawn into it.
  for (int y = g.rows(); y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) img.set(x, y, kStrip);
  layout_legend(legend, g.cols(), &img, g.rows());
  return img;
}

void write_bev_png(const std::string& path, const BevPicture& pic) {
  write_png(path, render_bev(pic));
}

}  // namespace coopsim::jobs
