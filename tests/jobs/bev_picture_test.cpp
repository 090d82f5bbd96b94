// The BEV picture of `coopsim run`, rendered from a small synthetic frame (an ego ring of
// vehicle points and one of ground points, a partner ring, two GT boxes, one predicted box): drawn
// in metres at 10 px/m (1024 px for the 102.4 m default area), each element in its colour where its
// geometry says, each partner's points in a colour of its own, and a caption strip with text.
#include <gtest/gtest.h>

#include <unistd.h>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "coopsim/common/error.hpp"
#include "coopsim/common/seg_class.hpp"
#include "coopsim/jobs/bev_picture.hpp"

namespace coopsim::jobs {
namespace {

PointCloud ring_cloud(double cx, double cy, double r, int n,
                      SemanticLabel label = SemanticLabel::kVehicle) {
  PointCloud c;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    c.push_back(static_cast<float>(cx + r * std::cos(a)), static_cast<float>(cy + r * std::sin(a)),
                0.f, 1.f, label, -1, 0);
  }
  return c;
}

bool is(const Image& img, int x, int y, Rgb rgb) {
  const std::uint8_t* p = img.at(x, y);
  return p[0] == rgb[0] && p[1] == rgb[1] && p[2] == rgb[2];
}

int count_colour(const Image& img, Rgb rgb, int y0 = 0, int y1 = -1) {
  int n = 0;
  for (int y = y0; y < (y1 < 0 ? img.height : y1); ++y)
    for (int x = 0; x < img.width; ++x) n += is(img, x, y, rgb) ? 1 : 0;
  return n;
}

// The pixel under a point given in metres.
bool colour_at_m(const Image& img, const BevLayout& l, double x_m, double y_m, Rgb rgb) {
  const Vec2 p = l.to_px(x_m, y_m);
  return is(img, static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)), rgb);
}

// Boxes with yaw 0: the midpoints of their front and left edges lie on the outline.
const BevBox kGtSeen{15.05, -10.05, 0.8, 4.5, 1.9, 1.6, 0.0, 1.0};
const BevBox kGtUnseen{-20.05, 15.05, 0.8, 4.5, 1.9, 1.6, 0.0, 1.0};
const BevBox kPred{-15.05, -20.05, 0.8, 4.5, 1.9, 1.6, 0.0, 0.87};

struct Frame {
  PointCloud ego = ring_cloud(0, 0, 8, 600);
  BevPicture pic;
  Frame() {
    const PointCloud ground = ring_cloud(0, 0, 12, 900, SemanticLabel::kRoad);
    for (size_t i = 0; i < ground.size(); ++i)
      ego.push_back(ground.x[i], ground.y[i], 0.f, 1.f, SemanticLabel::kRoad, -1, 0);
    pic.ego_id = "cav0";
    pic.ego_cloud = &ego;
    pic.gt = {{kGtSeen, true}, {kGtUnseen, false}};
    pic.predicted = {kPred};
    pic.comm_range_m = 40;
    pic.step = 20;
    pic.sim_time_s = 2.0;
    pic.method = "core";
  }
  void add_partner() { pic.partners.push_back({"cav1", ring_cloud(20, 10, 5, 600), {20, 10}}); }
};

TEST(BevPicture, IsAtLeast768PxAndDrawnInMetres) {
  Frame f;
  const BevLayout l = bev_layout(f.pic);
  EXPECT_EQ(l.width, 1024);
  EXPECT_EQ(l.bev_height, 1024);
  const Image img = render_bev(f.pic);
  EXPECT_EQ(img.width, l.width);
  EXPECT_EQ(img.height, l.height);
  EXPECT_GT(l.bev_top, 0) << "no caption strip";
  EXPECT_GT(l.height, l.bev_top + l.bev_height) << "no legend strip";
  // Half the scale: same metres, half the pixels.
  f.pic.px_per_m = 5;
  EXPECT_EQ(bev_layout(f.pic).width, 512);
  f.pic.px_per_m = 0.5;
  EXPECT_THROW(bev_layout(f.pic), Error);
}

TEST(BevPicture, BoxOutlinesHaveTheirColours) {
  Frame f;
  const BevLayout l = bev_layout(f.pic);
  const Image img = render_bev(f.pic);
  for (const auto& [b, rgb] : {std::pair{kGtSeen, kBevGtColour},
                               {kGtUnseen, kBevGtUnseenColour},
                               {kPred, kBevPredColour}}) {
    EXPECT_TRUE(colour_at_m(img, l, b.x_m + 0.5 * b.length_m, b.y_m + 0.3, rgb)) << b.x_m;
    EXPECT_TRUE(colour_at_m(img, l, b.x_m - 1.0, b.y_m + 0.5 * b.width_m, rgb)) << b.x_m;
    EXPECT_TRUE(colour_at_m(img, l, b.x_m - 1.0, b.y_m - 0.5 * b.width_m, rgb)) << b.x_m;
    // Inside, away from the heading tick, the background shows.
    EXPECT_TRUE(colour_at_m(img, l, b.x_m - 1.0, b.y_m + 0.4, kBevBackground)) << b.x_m;
  }
}

TEST(BevPicture, EgoAndPartnerPointsHaveTheirColours) {
  Frame f;
  f.add_partner();
  const BevLayout l = bev_layout(f.pic);
  const Image img = render_bev(f.pic);
  for (const double a : {0.3, 2.0, 4.0}) {
    EXPECT_TRUE(colour_at_m(img, l, 8 * std::cos(a), 8 * std::sin(a), kBevEgoColour)) << a;
    EXPECT_TRUE(
        colour_at_m(img, l, 20 + 5 * std::cos(a), 10 + 5 * std::sin(a), bev_partner_colour(0)))
        << a;
  }
  // Ground returns in the dim shade of the ego's colour.
  EXPECT_TRUE(
      colour_at_m(img, l, 12 * std::cos(0.3), 12 * std::sin(0.3), bev_ground_shade(kBevEgoColour)));
  // The partner's colour is in the BEV area (points, marker) and in the legend; no other
  // partner colour is anywhere.
  EXPECT_GT(count_colour(img, bev_partner_colour(0), l.bev_top, l.bev_top + l.bev_height), 600);
  EXPECT_GT(count_colour(img, bev_partner_colour(0), l.bev_top + l.bev_height), 100);
  for (size_t i = 1; i < 7; ++i) EXPECT_EQ(count_colour(img, bev_partner_colour(i)), 0) << i;
}

TEST(BevPicture, NoPartnerColourWhenNoPartnerWasUsed) {
  Frame f;
  const Image img = render_bev(f.pic);
  for (size_t i = 0; i < 7; ++i) EXPECT_EQ(count_colour(img, bev_partner_colour(i)), 0) << i;
}

TEST(BevPicture, MapUnderlayIsDrawnInMetres) {
  Frame f;
  f.pic.map_grid = BevGrid::square(102.4, 256);  // 0.4 m cells: 4 px each
  f.pic.map_labels.assign(256 * 256, seg_label(SegClass::kBackground));
  for (int row = 0; row < 256; ++row)
    for (int col = 0; col < 256; ++col) {
      std::uint8_t& c = f.pic.map_labels[static_cast<size_t>(row) * 256 + col];
      if (col < 128) c = seg_label(SegClass::kRoad);   // x < 0
      if (col == 200) c = seg_label(SegClass::kLane);  // x in [28.8, 29.2)
    }
  const BevLayout l = bev_layout(f.pic);
  const Image img = render_bev(f.pic);
  EXPECT_TRUE(colour_at_m(img, l, -30, 30, kBevRoadColour));
  EXPECT_TRUE(colour_at_m(img, l, 30, 30, kBevBackground));
  EXPECT_TRUE(colour_at_m(img, l, 29.0, 30, kBevLaneColour));
  EXPECT_TRUE(colour_at_m(img, l, 29.3, 30, kBevBackground));
}

TEST(BevPicture, CaptionStripHoldsText) {
  Frame f;
  f.add_partner();
  const BevLayout l = bev_layout(f.pic);
  const Image img = render_bev(f.pic);
  // Every caption line has text pixels (not the strip's uniform colour).
  const std::uint8_t* strip = img.at(img.width - 1, 0);
  for (int line = 0; line < 3; ++line) {
    int text = 0;
    for (int y = 8 + 20 * line; y < 8 + 20 * line + 16; ++y)
      for (int x = 0; x < img.width; ++x) text += img.at(x, y)[0] != strip[0] ? 1 : 0;
    EXPECT_GT(text, 300) << "caption line " << line;
  }
  EXPECT_LT(l.bev_top, 100) << "caption strip taller than three lines";
}

TEST(BevPicture, PngOf1024PxIsWrittenQuickly) {
  Frame f;
  f.add_partner();
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("coopsim_bev_" + std::to_string(getpid()) + ".png"))
                               .string();
  const auto t0 = std::chrono::steady_clock::now();
  write_bev_png(path, f.pic);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const Image back = read_png(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.width, 1024);
  EXPECT_EQ(back.data, render_bev(f.pic).data);
  RecordProperty("render_and_write_ms", std::to_string(ms));
  std::printf("render + write of a %dx%d BEV PNG: %.1f ms\n", back.width, back.height, ms);
  EXPECT_LT(ms, 1000.0) << "far slower than the ~100 ms budget";
}

}  // namespace
}  // namespace coopsim::jobs
