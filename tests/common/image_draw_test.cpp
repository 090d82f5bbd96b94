// The round and axis-aligned primitives of image.hpp and the 8 x 16 font: pixel counts
// and positions a correct raster must give.
#include <gtest/gtest.h>

#include <cmath>

#include "coopsim/common/font_8x16.hpp"
#include "coopsim/common/image.hpp"

using namespace coopsim;

namespace {

constexpr std::array<std::uint8_t, 3> kWhite{255, 255, 255};

int count_set(const Image& img) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += img.at(x, y)[0] != 0;
  return n;
}

}  // namespace

TEST(ImageDraw, FillRectIsHalfOpenAndClipped) {
  Image img(10, 10, 3);
  fill_rect(img, 2, 3, 5, 7, kWhite);
  EXPECT_EQ(count_set(img), 3 * 4);
  EXPECT_EQ(img.at(2, 3)[0], 255);
  EXPECT_EQ(img.at(5, 3)[0], 0);
  fill_rect(img, -5, -5, 1, 20, kWhite);  // clipped to column 0
  EXPECT_EQ(count_set(img), 12 + 10);
}

TEST(ImageDraw, DiscHasTheAreaOfItsRadius) {
  Image img(200, 200, 1);
  fill_disc(img, {100, 100}, 40, kWhite);
  EXPECT_NEAR(count_set(img), M_PI * 40 * 40, 0.01 * M_PI * 40 * 40);
  EXPECT_EQ(img.at(100, 100)[0], 255);
  EXPECT_EQ(img.at(100, 100 - 41)[0], 0);
  EXPECT_EQ(img.at(100, 100 - 39)[0], 255);
}

TEST(ImageDraw, CircleIsARingOfItsWidth) {
  Image img(300, 300, 1);
  draw_circle(img, {150, 150}, 100, 2.0, kWhite);
  const double ring = M_PI * (101.0 * 101.0 - 99.0 * 99.0);
  EXPECT_NEAR(count_set(img), ring, 0.02 * ring);
  EXPECT_EQ(img.at(150, 150)[0], 0) << "centre filled";
  EXPECT_EQ(img.at(150 + 100, 150)[0], 255);  // centre 250.5: 0.5 px from the radius
  // Dashes of 10 px with gaps as long: about half the ring.
  Image dashed(300, 300, 1);
  draw_circle(dashed, {150, 150}, 100, 2.0, kWhite, 10.0);
  EXPECT_NEAR(count_set(dashed), 0.5 * ring, 0.06 * ring);
}

TEST(ImageDraw, CircleLargerThanTheImageDrawsOnlyItsVisibleArc) {
  Image img(100, 100, 1);
  draw_circle(img, {50, 50}, 60, 2.0, kWhite);  // only the corners are reached
  EXPECT_GT(count_set(img), 0);
  EXPECT_EQ(img.at(50, 0)[0], 0);
  EXPECT_EQ(img.at(50, 50)[0], 0);
}

TEST(Font8x16, GlyphsSitInTheirCells) {
  EXPECT_EQ(text16_width("abc"), 24);
  EXPECT_EQ(text16_width("abc", 2), 48);
  Image img(8 * 3, 16, 1);
  draw_text16(img, 0, 0, "H|_", kWhite);
  // 'H': two-pixel stems in columns 0-1 and 5-6 over rows 2-11, the bar on row 6.
  for (int y = 2; y <= 11; ++y) {
    EXPECT_EQ(img.at(0, y)[0], 255) << y;
    EXPECT_EQ(img.at(6, y)[0], 255) << y;
    EXPECT_EQ(img.at(3, y)[0], y == 6 ? 255 : 0) << y;
  }
  for (int x = 0; x < 24; ++x) EXPECT_EQ(img.at(x, 0)[0], 0) << "row 0 is blank";
  for (int y = 0; y < 16; ++y) EXPECT_EQ(img.at(7, y)[0], 0) << "column 7 is the gap";
  EXPECT_EQ(img.at(16, 13)[0], 255) << "'_' sits on the descender row";
}

TEST(Font8x16, UnknownCharacterIsAHollowBox) {
  Image img(8, 16, 1);
  draw_text16(img, 0, 0, std::string(1, '\x01'), kWhite);
  EXPECT_EQ(img.at(0, 2)[0], 255);
  EXPECT_EQ(img.at(6, 11)[0], 255);
  EXPECT_EQ(img.at(3, 6)[0], 0);
}

TEST(Font8x16, ScaleAndClipping) {
  Image img(10, 10, 1);
  draw_text16(img, -4, -8, "Wide text off the image", kWhite, 2);  // no crash, some pixels
  EXPECT_GT(count_set(img), 0);
}
