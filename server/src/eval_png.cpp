#include "eval_png.hpp"

#include <algorithm>

#include "coopsim/dataset/frame_record.hpp"

namespace coopsim::server {

namespace {

using Rgb = std::array<std::uint8_t, 3>;

void outline(Image& img, const BevGrid& grid, int scale, const std::vector<Vec2>& ego_pts,
             double width_px, Rgb rgb) {
  std::vector<Vec2> px;
  for (const auto& p : ego_pts) {
    const Vec2 q = dataset::ego_to_png_px(grid, p.x, p.y);
    px.push_back({q.x * scale, q.y * scale});
  }
  px.push_back(px.front());
  draw_polyline(img, px, width_px, rgb);
}

}  // namespace

void write_eval_png(const std::string& path, const EvalFrame& frame, const MethodOutput& out,
                    double min_score_draw) {
  const BevGrid& grid = frame.mask_grid;
  // About 512 px whatever the grid, so boxes stay readable.
  const int scale = std::max(1, 512 / std::max(1, grid.cols()));
  Image img(grid.cols() * scale, grid.rows() * scale, 3, 20);
  if (frame.has_gt_masks) {
    const Image& road = frame.gt_masks.road;
    const Image& lane = frame.gt_masks.lane;
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) {
        const int gx = x / scale, gy = y / scale;
        if (road.inside(gx, gy) && *road.at(gx, gy)) img.set(x, y, {60, 60, 60});
        if (lane.inside(gx, gy) && *lane.at(gx, gy)) img.set(x, y, {150, 150, 110});
      }
    }
  }
  const EvalArea& a = frame.area;
  if (a.radius_m > 0.0) {
    std::vector<Vec2> circle;
    for (int k = 0; k < 72; ++k)
      circle.push_back({a.radius_m * std::cos(k * kPi / 36), a.radius_m * std::sin(k * kPi / 36)});
    outline(img, grid, scale, circle, 1.5, {40, 90, 220});
  } else {
    outline(img, grid, scale,
            {{-a.half_x_m, -a.half_y_m},
             {a.half_x_m, -a.half_y_m},
             {a.half_x_m, a.half_y_m},
             {-a.half_x_m, a.half_y_m}},
            1.5, {40, 90, 220});
  }
  for (const auto& g : frame.gt)
    outline(img, grid, scale, bev_corners(g.box), 3.0,
            g.visible ? Rgb{40, 210, 60} : Rgb{120, 120, 120});
  for (const auto& b : out.boxes)
    if (b.score >= min_score_draw) outline(img, grid, scale, bev_corners(b), 1.5, {235, 50, 40});
  // The ego: a white triangle pointing along +x.
  std::vector<Vec2> ego;
  for (const Vec2 p : {Vec2{2.5, 0.0}, Vec2{-2.0, 1.2}, Vec2{-2.0, -1.2}}) {
    const Vec2 q = dataset::ego_to_png_px(grid, p.x, p.y);
    ego.push_back({q.x * scale, q.y * scale});
  }
  fill_polygon(img, ego, {255, 255, 255});
  write_png(path, img);
}

}  // namespace coopsim::server
