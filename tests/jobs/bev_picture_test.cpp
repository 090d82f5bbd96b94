// The BEV picture of `coopsim run`: each partner's points in a colour of its own, none
// of those colours when no partner was used, a legend strip below the BEV area, the
// segmentation underlay faint (darker than every point colour).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "coopsim/jobs/bev_picture.hpp"

namespace coopsim::jobs {
namespace {

PointCloud ring_cloud(double cx, double cy, double r, int n) {
  PointCloud c;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    c.push_back(static_cast<float>(cx + r * std::cos(a)), static_cast<float>(cy + r * std::sin(a)),
                0.f, 1.f, SemanticLabel::kRoad, -1, 0);
  }
  return c;
}

int count_colour(const Image& img, Rgb rgb) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.at(x, y);
      n += (p[0] == rgb[0] && p[1] == rgb[1] && p[2] == rgb[2]) ? 1 : 0;
    }
  return n;
}

BevPicture base_picture(const PointCloud& ego) {
  BevPicture pic;
  pic.grid = BevGrid::square(80.0, 200);
  pic.seg_grid = BevGrid::square(80.0, 100);
  pic.seg_labels.assign(100 * 100, 2);  // all road
  pic.ego_id = "cav0";
  pic.ego_cloud = &ego;
  pic.gt.push_back({BevBox{10, 0, 0.8, 4.5, 1.9, 1.6, 0.0, 1.0}, true});
  pic.predicted.push_back(BevBox{10.5, 0.3, 0.8, 4.4, 1.9, 1.6, 0.1, 0.9});
  return pic;
}

TEST(BevPicture, EachUsedPartnerHasItsOwnColour) {
  const PointCloud ego = ring_cloud(0, 0, 8, 400);
  BevPicture pic = base_picture(ego);
  pic.partners.push_back({"cav1", ring_cloud(20, 10, 5, 300)});
  pic.partners.push_back({"fill11", ring_cloud(-20, -10, 5, 300)});
  const Image img = render_bev(pic);
  EXPECT_EQ(img.width, pic.grid.cols());
  EXPECT_GT(img.height, pic.grid.rows()) << "no legend strip";
  ASSERT_NE(bev_partner_colour(0), bev_partner_colour(1));
  // Points in the BEV area plus the legend swatch (7 x 7) of each partner.
  for (size_t i = 0; i < 2; ++i) EXPECT_GT(count_colour(img, bev_partner_colour(i)), 49 + 50);
  for (size_t i = 2; i < 7; ++i) EXPECT_EQ(count_colour(img, bev_partner_colour(i)), 0) << i;
  EXPECT_GT(count_colour(img, {235, 235, 235}), 50) << "ego points";
}

TEST(BevPicture, NoPartnerColourWhenNoPartnerWasUsed) {
  const PointCloud ego = ring_cloud(0, 0, 8, 400);
  const Image img = render_bev(base_picture(ego));
  for (size_t i = 0; i < 7; ++i) EXPECT_EQ(count_colour(img, bev_partner_colour(i)), 0) << i;
}

TEST(BevPicture, SegmentationIsAFaintUnderlay) {
  const PointCloud ego;  // no points: away from the boxes only the underlay is left
  const Image img = render_bev(base_picture(ego));
  const std::uint8_t* p = img.at(20, 20);
  EXPECT_GT(p[0], 0) << "road underlay missing";
  EXPECT_LT(std::max({p[0], p[1], p[2]}), 100) << "underlay not faint";
  EXPECT_EQ(p[0], p[1]) << "road is grey";
}

}  // namespace
}  // namespace coopsim::jobs
