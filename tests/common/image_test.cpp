#include <gtest/gtest.h>

#include <filesystem>

#include "coopsim/common/error.hpp"
#include "coopsim/common/image.hpp"

using namespace coopsim;

static int count_set(const Image& img) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += img.at(x, y)[0] != 0;
  return n;
}

TEST(Image, PngRoundTripRgbAndGray) {
  const auto dir = std::filesystem::temp_directory_path();
  Image rgb(17, 9, 3);
  for (size_t i = 0; i < rgb.data.size(); ++i) rgb.data[i] = static_cast<std::uint8_t>(i * 7);
  write_png((dir / "coopsim_rgb.png").string(), rgb);
  Image back = read_png((dir / "coopsim_rgb.png").string());
  EXPECT_EQ(back.width, 17);
  EXPECT_EQ(back.height, 9);
  EXPECT_EQ(back.channels, 3);
  EXPECT_EQ(back.data, rgb.data);

  Image gray(5, 3, 1, 200);
  write_png((dir / "coopsim_gray.png").string(), gray);
  EXPECT_EQ(read_png((dir / "coopsim_gray.png").string()).data, gray.data);
}

TEST(Image, ReadRejectsNonPng) {
  const auto path = (std::filesystem::temp_directory_path() / "coopsim_not.png").string();
  FILE* f = std::fopen(path.c_str(), "wb");
  std::fputs("hello", f);
  std::fclose(f);
  EXPECT_THROW(read_png(path), Error);
  EXPECT_THROW(read_png("/nonexistent/x.png"), Error);
}

TEST(Image, FillAxisAlignedSquareCoversExactPixels) {
  Image img(10, 10, 1);
  fill_polygon(img, {{2, 2}, {6, 2}, {6, 5}, {2, 5}}, {255, 0, 0});
  EXPECT_EQ(count_set(img), 4 * 3);
  EXPECT_NE(img.at(2, 2)[0], 0);
  EXPECT_NE(img.at(5, 4)[0], 0);
  EXPECT_EQ(img.at(6, 4)[0], 0);
  EXPECT_EQ(img.at(5, 5)[0], 0);
}

TEST(Image, FillNonConvexPolygonLeavesNotchEmpty) {
  // A U shape: 10x10 with a 4-wide notch from the top down to y = 6.
  Image img(12, 12, 1);
  fill_polygon(img, {{0, 0}, {3, 0}, {3, 6}, {7, 6}, {7, 0}, {10, 0}, {10, 10}, {0, 10}},
               {1, 0, 0});
  EXPECT_EQ(count_set(img), 100 - 4 * 6);
  EXPECT_EQ(img.at(5, 2)[0], 0);
  EXPECT_NE(img.at(5, 8)[0], 0);
}

TEST(Image, RotatedBoxAreaMatches) {
  Image img(100, 100, 1);
  fill_polygon(img, box_corners({50, 50}, 40, 20, 0.5), {1, 0, 0});
  EXPECT_NEAR(count_set(img), 800, 30);
}

TEST(Image, ThickLineWidth) {
  Image img(50, 50, 1);
  draw_line(img, {10, 25}, {40, 25}, 3.0, {1, 0, 0});
  EXPECT_NEAR(count_set(img), 33 * 3, 4);
}
