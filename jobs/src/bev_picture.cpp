#include "coopsim/jobs/bev_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "coopsim/common/bitmap_font.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/font_8x16.hpp"
#include "coopsim/common/seg_class.hpp"

namespace coopsim::jobs {

namespace {
// Colours of everything that is not a partner; bev_partner_colour avoids all of them.
constexpr Rgb kText{225, 225, 225}, kTextDim{160, 160, 170}, kStrip{22, 22, 28}, kShadow{0, 0, 0},
    kRange{150, 150, 165};
constexpr Rgb kPartners[7] = {{255, 150, 30},  {40, 200, 230}, {230, 60, 200}, {240, 230, 40},
                              {150, 100, 255}, {0, 150, 130},  {255, 190, 200}};
constexpr int kPadPx = 8, kLinePx = 20, kSwatchPx = 14, kCaptionLines = 3;
constexpr double kLineW = 2.0;  // box outlines, px

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// Text with a one-pixel dark halo, readable over points and boxes.
void draw_label(Image& img, int x, int y, const std::string& s, Rgb rgb) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (dx || dy) draw_text16(img, x + dx, y + dy, s, kShadow);
  draw_text16(img, x, y, s, rgb);
}

void draw_box(Image& img, const BevLayout& l, const BevBox& b, Rgb rgb) {
  std::vector<Vec2> pts;
  for (const Vec2& c : bev_corners(b)) pts.push_back(l.to_px(c.x, c.y));
  pts.push_back(pts.front());
  draw_polyline(img, pts, kLineW, rgb);
  // A tick from the centre to the front so the yaw is readable.
  const Vec2 front{b.x_m + 0.5 * b.length_m * std::cos(b.yaw_rad),
                   b.y_m + 0.5 * b.length_m * std::sin(b.yaw_rad)};
  draw_line(img, l.to_px(b.x_m, b.y_m), l.to_px(front.x, front.y), 1.0, rgb);
}

bool is_ground(std::uint8_t label) {
  const auto l = static_cast<SemanticLabel>(label);
  return l == SemanticLabel::kRoad || l == SemanticLabel::kLaneMarking ||
         l == SemanticLabel::kTerrain;
}

// Ground returns as 1 px dots in the dim shade (the rings would hide everything else);
// the rest (vehicles, buildings) as 2 x 2 px dots (0.2 m at 10 px/m) in full colour
// on top. Clipped to the BEV area.
void draw_cloud(Image& img, const BevLayout& l, const PointCloud& c, Rgb rgb) {
  const int y_end = l.bev_top + l.bev_height;
  const Rgb dim = bev_ground_shade(rgb);
  for (int pass = 0; pass < 2; ++pass)
    for (size_t i = 0; i < c.size(); ++i) {
      const bool ground = i < c.label.size() && is_ground(c.label[i]);
      if (ground != (pass == 0)) continue;
      const Vec2 p = l.to_px(c.x[i], c.y[i]);
      const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
      const int s = ground ? 1 : 2;
      fill_rect(img, std::max(x, 0), std::max(y, l.bev_top), std::min(x + s, l.width),
                std::min(y + s, y_end), ground ? dim : rgb);
    }
}

// Each pixel of the BEV area takes the label of the map cell under its centre.
void draw_map(Image& img, const BevLayout& l, const BevPicture& pic) {
  const BevGrid& g = pic.map_grid;
  if (pic.map_labels.size() != static_cast<size_t>(g.rows()) * g.cols()) return;
  for (int y = 0; y < l.bev_height; ++y) {
    const double y_m = l.area.y_max_m - (y + 0.5) / l.px_per_m;
    for (int x = 0; x < l.width; ++x) {
      int row = 0, col = 0;
      if (!g.cell_of(l.area.x_min_m + (x + 0.5) / l.px_per_m, y_m, row, col)) continue;
      const std::uint8_t label = pic.map_labels[static_cast<size_t>(row) * g.cols() + col];
      if (label == seg_label(SegClass::kRoad)) img.set(x, l.bev_top + y, kBevRoadColour);
      if (label == seg_label(SegClass::kLane)) img.set(x, l.bev_top + y, kBevLaneColour);
    }
  }
}

// A marker at each partner's lidar with its id; one outside the area sits on the border
// and also says how far away it is.
void draw_partner_markers(Image& img, const BevLayout& l, const BevPicture& pic) {
  for (size_t i = 0; i < pic.partners.size(); ++i) {
    const BevPartnerCloud& p = pic.partners[i];
    const Vec2 q = l.to_px(p.lidar_m.x, p.lidar_m.y);
    const double m = 8;
    const Vec2 c{std::clamp(q.x, m, l.width - m),
                 std::clamp(q.y, l.bev_top + m, l.bev_top + l.bev_height - m)};
    const bool inside = c.x == q.x && c.y == q.y;
    fill_disc(img, c, 7, kShadow);
    fill_disc(img, c, 5, bev_partner_colour(i));
    const std::string label =
        inside ? p.sender : p.sender + fmt(" %.0f m", std::hypot(p.lidar_m.x, p.lidar_m.y));
    const int w = text16_width(label);
    const int x =
        c.x + 10 + w < l.width ? static_cast<int>(c.x) + 10 : static_cast<int>(c.x) - 10 - w;
    const int y = std::clamp(static_cast<int>(c.y) - 8, l.bev_top, l.bev_top + l.bev_height - 16);
    draw_label(img, x, y, label, bev_partner_colour(i));
  }
}

void draw_ego_marker(Image& img, const BevLayout& l, const BevPicture& pic) {
  const Vec2 o = l.to_px(0, 0);
  const std::vector<Vec2> tri = {{o.x + 12, o.y}, {o.x - 7, o.y - 7}, {o.x - 7, o.y + 7}};
  fill_polygon(img, tri, kShadow);
  fill_polygon(img, {{o.x + 9, o.y}, {o.x - 5, o.y - 5}, {o.x - 5, o.y + 5}}, kBevEgoColour);
  draw_label(img, static_cast<int>(o.x) - 12, static_cast<int>(o.y) + 10, pic.ego_id,
             kBevEgoColour);
}

void draw_scale_bar(Image& img, const BevLayout& l) {
  const int x0 = 16, y = l.bev_top + l.bev_height - 16;
  const int len = static_cast<int>(std::lround(10.0 * l.px_per_m));
  fill_rect(img, x0 - 1, y - 1, x0 + len + 1, y + 3, kShadow);
  fill_rect(img, x0, y, x0 + len, y + 2, kText);
  fill_rect(img, x0, y - 6, x0 + 2, y + 2, kText);
  fill_rect(img, x0 + len - 2, y - 6, x0 + len, y + 2, kText);
  draw_label(img, x0 + len + 8, y - 9, "10 m", kText);
}

void draw_scores(Image& img, const BevLayout& l, const BevPicture& pic) {
  for (const BevBox& b : pic.predicted) {
    double y_min = 1e9, x_max = -1e9;  // the box's upper right corner in the picture
    for (const Vec2& c : bev_corners(b)) {
      const Vec2 p = l.to_px(c.x, c.y);
      y_min = std::min(y_min, p.y);
      x_max = std::max(x_max, p.x);
    }
    const std::string s = fmt("%.2f", b.score);
    const int x = static_cast<int>(x_max) + 2, y = static_cast<int>(y_min) - kGlyphH - 1;
    fill_rect(img, x - 1, y - 1, x + text_width(s, 1) + 1, y + kGlyphH + 1, kShadow);
    draw_text(img, x, y, s, 1, kBevPredColour);
  }
}

std::vector<std::string> caption_lines(const BevPicture& pic) {
  std::string partners;
  for (const BevPartnerCloud& p : pic.partners)
    partners += (partners.empty() ? "" : ", ") + p.sender;
  const server::AreaMatch m =
      server::match_in_area(pic.predicted, pic.gt, server::EvalArea{}, {0.5, 0.7});
  auto tp = [&](size_t t) {
    return std::count(m.outcome[t].begin(), m.outcome[t].end(),
                      server::MatchOutcome::kTruePositive);
  };
  return {"step " + std::to_string(pic.step) + fmt("   t = %.2f s", pic.sim_time_s) + "   method " +
              pic.method + "   ego " + pic.ego_id,
          "partners used (" + std::to_string(pic.partners.size()) +
              "): " + (partners.empty() ? "none" : partners) +
              (pic.comm_range_m > 0 ? fmt("   comm range %.0f m", pic.comm_range_m) : ""),
          "GT " + std::to_string(m.gt_visible) + " seen + " + std::to_string(m.gt_invisible) +
              " unseen   predicted " + std::to_string(m.scores.size()) + "   TP@0.5 " +
              std::to_string(tp(0)) + "   TP@0.7 " + std::to_string(tp(1)) + "   (scorer's area)"};
}

struct LegendEntry {
  std::string label;
  Rgb rgb;
  bool line = false;  // drawn as a line, not a filled swatch
};

std::vector<LegendEntry> legend_entries(const BevPicture& pic) {
  std::vector<LegendEntry> e = {{"ego " + pic.ego_id + " points", kBevEgoColour}};
  for (size_t i = 0; i < pic.partners.size(); ++i)
    e.push_back({pic.partners[i].sender + " points", bev_partner_colour(i)});
  e.push_back({"GT box", kBevGtColour, true});
  e.push_back({"GT unseen", kBevGtUnseenColour, true});
  e.push_back({"predicted (score)", kBevPredColour, true});
  if (pic.comm_range_m > 0) e.push_back({"comm range", kRange, true});
  e.push_back({"road", kBevRoadColour});
  e.push_back({"lane marking", kBevLaneColour});
  return e;
}

// Entries left to right, wrapping when the width is used up; returns the strip height
// and, when `img` is given, draws at y0.
int layout_legend(const std::vector<LegendEntry>& entries, int width_px, Image* img, int y0) {
  int x = kPadPx, row = 0;
  for (const LegendEntry& e : entries) {
    const int w = kSwatchPx + 6 + text16_width(e.label) + 3 * kPadPx;
    if (x > kPadPx && x + w > width_px) {
      x = kPadPx;
      ++row;
    }
    if (img) {
      const int y = y0 + kPadPx + row * kLinePx;
      if (e.line)
        fill_rect(*img, x, y + 7, x + kSwatchPx, y + 9, e.rgb);
      else
        fill_rect(*img, x, y + 1, x + kSwatchPx, y + 1 + kSwatchPx, e.rgb);
      draw_text16(*img, x + kSwatchPx + 6, y, e.label, kText);
    }
    x += w;
  }
  return 2 * kPadPx + (row + 1) * kLinePx;
}
}  // namespace

Rgb bev_partner_colour(size_t partner_index) {
  return kPartners[partner_index % 7];
}

Rgb bev_ground_shade(Rgb rgb) {
  Rgb out;
  for (int k = 0; k < 3; ++k)
    out[k] = static_cast<std::uint8_t>((rgb[k] * 9 + kBevBackground[k] * 11) / 20);
  return out;
}

BevLayout bev_layout(const BevPicture& pic) {
  if (!(pic.px_per_m >= 1.0 && pic.px_per_m <= 40.0))
    throw Error("bev_picture", "px_per_m must be in [1, 40]");
  BevLayout l;
  l.area = pic.area;
  l.px_per_m = pic.px_per_m;
  l.width = static_cast<int>(std::lround((pic.area.x_max_m - pic.area.x_min_m) * pic.px_per_m));
  l.bev_height =
      static_cast<int>(std::lround((pic.area.y_max_m - pic.area.y_min_m) * pic.px_per_m));
  if (l.width < 1 || l.bev_height < 1) throw Error("bev_picture", "empty BEV area");
  l.bev_top = 2 * kPadPx + kCaptionLines * kLinePx;
  l.height = l.bev_top + l.bev_height + layout_legend(legend_entries(pic), l.width, nullptr, 0);
  return l;
}

Image render_bev(const BevPicture& pic) {
  const BevLayout l = bev_layout(pic);
  Image img(l.width, l.height, 3, 0);
  fill_rect(img, 0, 0, l.width, l.bev_top, kStrip);
  fill_rect(img, 0, l.bev_top, l.width, l.bev_top + l.bev_height, kBevBackground);
  fill_rect(img, 0, l.bev_top + l.bev_height, l.width, l.height, kStrip);
  draw_map(img, l, pic);
  if (pic.comm_range_m > 0) {
    const Vec2 o = l.to_px(0, 0);
    draw_circle(img, o, pic.comm_range_m * l.px_per_m, 2.0, kRange, 12.0);
  }
  for (size_t i = 0; i < pic.partners.size(); ++i)
    draw_cloud(img, l, pic.partners[i].cloud, bev_partner_colour(i));
  if (pic.ego_cloud) draw_cloud(img, l, *pic.ego_cloud, kBevEgoColour);
  for (const server::GtBox& b : pic.gt)
    draw_box(img, l, b.box, b.visible ? kBevGtColour : kBevGtUnseenColour);
  for (const BevBox& b : pic.predicted) draw_box(img, l, b, kBevPredColour);
  draw_scores(img, l, pic);
  draw_ego_marker(img, l, pic);
  draw_partner_markers(img, l, pic);
  draw_scale_bar(img, l);
  // The strips last: a box at an edge of the area may have drawn into them.
  fill_rect(img, 0, 0, l.width, l.bev_top, kStrip);
  fill_rect(img, 0, l.bev_top + l.bev_height, l.width, l.height, kStrip);
  const std::vector<std::string> caption = caption_lines(pic);
  for (size_t i = 0; i < caption.size(); ++i)
    draw_text16(img, kPadPx, kPadPx + static_cast<int>(i) * kLinePx, caption[i],
                i == 0 ? kText : kTextDim);
  layout_legend(legend_entries(pic), l.width, &img, l.bev_top + l.bev_height);
  return img;
}

void write_bev_png(const std::string& path, const BevPicture& pic) {
  write_png(path, render_bev(pic));
}

}  // namespace coopsim::jobs
