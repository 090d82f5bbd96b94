#include "coopsim/sim_bridge/static_world_render.hpp"

#include <algorithm>
#include <cmath>

#include "coopsim/common/error.hpp"

namespace coopsim::sim_bridge {

Image render_world(const StaticWorld& world, const WorldRenderConfig& cfg) {
  if (!(cfg.m_per_px > 0.0) || cfg.max_side_px < 16)
    throw Error("WorldRenderConfig", "bad resolution");
  const Bbox b = world.bounds();
  const double x0 = b.xmin_m - cfg.margin_m, y0 = b.ymin_m - cfg.margin_m;
  const double w_m = b.xmax_m - b.xmin_m + 2 * cfg.margin_m,
               h_m = b.ymax_m - b.ymin_m + 2 * cfg.margin_m;
  const double mpp = std::max(cfg.m_per_px, std::max(w_m, h_m) / cfg.max_side_px);
  const int w = std::max(1, static_cast<int>(std::ceil(w_m / mpp)));
  const int h = std::max(1, static_cast<int>(std::ceil(h_m / mpp)));
  Image img(w, h, 3, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) img.set(x, y, {34, 52, 34});
  }
  // North up: image y grows southwards.
  auto px = [&](const std::vector<Vec2>& pts) {
    std::vector<Vec2> out;
    for (const Vec2& p : pts) out.push_back({(p.x - x0) / mpp, h - (p.y - y0) / mpp});
    return out;
  };
  for (const auto& r : world.road) {
    if (r.kind == SurfaceKind::kLane) fill_polygon(img, px(r.outline), {100, 100, 100});
  }
  for (const auto& r : world.road) {
    if (r.kind == SurfaceKind::kJunction) fill_polygon(img, px(r.outline), {125, 125, 125});
  }
  const double line_px = std::max(1.0, 0.15 / mpp);
  for (const auto& m : world.markings) {
    for (const auto& d : m.dashes) draw_polyline(img, px(d), line_px, {245, 245, 245});
  }
  for (const auto& bd : world.buildings) fill_polygon(img, px(bd.outline), {150, 95, 60});
  return img;
}

}  // namespace coopsim::sim_bridge
