#include <gtest/gtest.h>

#include <cstdlib>

#include "YuvFrame.hpp"

TEST(YuvFrame, KnownColoursConvert) {
  int y, u, v;
  sim::rgbPixelToYuv(255, 255, 255, y, u, v);
  EXPECT_EQ(y, 255);
  EXPECT_NEAR(u, 128, 1);
  EXPECT_NEAR(v, 128, 1);
  sim::rgbPixelToYuv(0, 0, 0, y, u, v);
  EXPECT_EQ(y, 0);
  EXPECT_EQ(u, 128);
  sim::rgbPixelToYuv(255, 0, 0, y, u, v);  // BT.601: Y 76, V at the top
  EXPECT_NEAR(y, 76, 1);
  EXPECT_NEAR(v, 255, 1);
  sim::rgbPixelToYuv(0, 0, 255, y, u, v);
  EXPECT_NEAR(y, 29, 1);
  EXPECT_NEAR(u, 255, 1);
}

TEST(YuvFrame, PacksYuyvPairsAndRoundTrips) {
  const int w = 4, h = 2;
  std::vector<std::uint8_t> rgb(w * h * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>((i * 37) % 256);
  // Pixel pairs share chroma, so make each pair the same colour for an exact round trip.
  for (int p = 0; p < w * h; p += 2)
    for (int c = 0; c < 3; ++c) rgb[(p + 1) * 3 + c] = rgb[p * 3 + c];
  sim::YuvFrame f;
  f.width = w;
  f.height = h;
  f.yuyv.resize(w * h * 2);
  sim::rgbToYuyv(rgb.data(), w, h, f.yuyv.data());
  int y, u, v;
  sim::rgbPixelToYuv(rgb[0], rgb[1], rgb[2], y, u, v);
  EXPECT_EQ(f.yuyv[0], y);  // Y0 U Y1 V
  EXPECT_EQ(f.yuyv[1], u);
  EXPECT_EQ(f.yuyv[2], y);
  EXPECT_EQ(f.yuyv[3], v);
  const std::vector<std::uint8_t> back = sim::yuyvToRgb(f);
  for (std::size_t i = 0; i < rgb.size(); ++i) EXPECT_NEAR(back[i], rgb[i], 2) << i;
}
