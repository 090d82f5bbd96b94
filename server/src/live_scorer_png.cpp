#include "live_scorer_png.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "coopsim/common/error.hpp"
#include "coopsim/common/image.hpp"

namespace coopsim::server {

namespace {

constexpr int kSizePx = 512;
constexpr double kPxPerM = kSizePx / 102.4;

Vec2 to_px(Vec2 ego) {
  return {kSizePx / 2.0 - ego.y * kPxPerM, kSizePx / 2.0 - ego.x * kPxPerM};
}

void outline(Image& img, const BevBox& b, double width_px, std::array<std::uint8_t, 3> rgb) {
  std::vector<Vec2> px;
  for (const Vec2& p : bev_corners(b)) px.push_back(to_px(p));
  px.push_back(px.front());
  draw_polyline(img, px, width_px, rgb);
}

}  // namespace

std::string render_cav_png(const CavStep& cav) {
  Image img(kSizePx, kSizePx, 3, 24);
  // 10 m rings of a faint grid so distances can be read off the picture.
  for (int k = -5; k <= 5; ++k) {
    const double m = k * 10.0;
    draw_line(img, to_px({m, -51.2}), to_px({m, 51.2}), 1.0, {45, 45, 45});
    draw_line(img, to_px({-51.2, m}), to_px({51.2, m}), 1.0, {45, 45, 45});
  }
  for (const GtBox& g : cav.gt)
    outline(img, g.box, 3.0,
            g.visible ? std::array<std::uint8_t, 3>{40, 210, 60}
                      : std::array<std::uint8_t, 3>{120, 120, 120});
  for (const BevBox& b : cav.boxes) outline(img, b, 1.5, {235, 50, 40});
  fill_polygon(img, {to_px({2.5, 0}), to_px({-1.5, 1.2}), to_px({-1.5, -1.2})}, {255, 255, 255});
  // common/image.hpp encodes to files only: go through a private temp file.
  char path[] = "/tmp/coopsim_bev_XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) throw Error("frame.png", "cannot create a temporary file");
  close(fd);
  std::string bytes;
  try {
    write_png(path, img);
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (...) {
    std::remove(path);
    throw;
  }
  std::remove(path);
  return bytes;
}

std::string render_stored_frame_png(const RunStore& store, std::int64_t run_id) {
  const std::string text = store.last_step_record(run_id);
  if (text.empty()) return {};
  const StepRecord r =
      step_record_from_json(text, store.path() + ": run " + std::to_string(run_id) + " last step");
  return r.cavs.empty() ? std::string() : render_cav_png(r.cavs.front());
}

}  // namespace coopsim::server
