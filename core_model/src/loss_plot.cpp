#include <algorithm>
#include <cmath>

#include "coopsim/common/image.hpp"
#include "coopsim/core_model/trainer.hpp"

namespace coopsim::core_model {

void write_loss_png(const std::string& path, const std::vector<EpochRecord>& history) {
  const int w = 640, h = 400, margin = 40;
  Image img(w, h, 3, 255);
  const std::array<std::uint8_t, 3> axis{0, 0, 0}, blue{30, 90, 220}, red{220, 40, 40},
      grid{220, 220, 220};
  // Log-scale y: losses fall by orders of magnitude, a linear axis flattens the tail.
  double lo = 1e30, hi = -1e30;
  for (const EpochRecord& e : history)
    for (double v : {e.train_loss, e.val_loss})
      if (v > 0 && std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (history.empty() || lo > hi) {
    write_png(path, img);
    return;
  }
  const double llo = std::floor(std::log10(lo)), lhi = std::max(llo + 1, std::ceil(std::log10(hi)));
  const int n = static_cast<int>(history.size());
  auto px = [&](int i) { return margin + (w - 2.0 * margin) * (n > 1 ? i / (n - 1.0) : 0.5); };
  auto py = [&](double v) {
    return h - margin - (h - 2.0 * margin) * (std::log10(std::max(v, lo)) - llo) / (lhi - llo);
  };
  for (double d = llo; d <= lhi; d += 1.0)  // one gridline per decade
    draw_line(img, {margin * 1.0, py(std::pow(10.0, d))}, {w - margin * 1.0, py(std::pow(10.0, d))},
              1, grid);
  draw_line(img, {margin * 1.0, h - margin * 1.0}, {w - margin * 1.0, h - margin * 1.0}, 2, axis);
  draw_line(img, {margin * 1.0, margin * 1.0}, {margin * 1.0, h - margin * 1.0}, 2, axis);
  std::vector<Vec2> tr, va;
  for (int i = 0; i < n; ++i) {
    tr.push_back({px(i), py(history[i].train_loss)});
    va.push_back({px(i), py(history[i].val_loss)});
  }
  draw_polyline(img, tr, 2, blue);
  draw_polyline(img, va, 2, red);
  write_png(path, img);
}

}  // namespace coopsim::core_model
