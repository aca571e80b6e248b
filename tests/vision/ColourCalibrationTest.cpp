// §4.8 colour calibration: the kernel classifier, its compilation to a table, and both file
// formats with their errors.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "perception/vision/ColourKernel.hpp"
#include "perception/vision/ColourTable.hpp"
#include "../support/ErrorText.hpp"

using namespace vision;

namespace {

std::string errorOf(const std::string& bytes) {
  return testsupport::errorText<std::runtime_error>([&] { ColourTable::parse(bytes, "t.ctable"); }, "");
}

std::string kernelErrorOf(const std::string& text) {
  return testsupport::errorText<std::runtime_error>([&] { ColourKernel::parse(text, "k.kernel"); }, "");
}

}  // namespace

TEST(ColourKernel, GeneralisesWithinTheRadiusOnly) {
  ColourKernel k(2.0f, 0.5f);
  k.addSample(120, 80, 190, Orange);
  k.addSample(100, 110, 100, Green);
  const ColourTable t = k.compile(0.2f);
  EXPECT_EQ(t.classify(120, 80, 190), Orange);
  EXPECT_EQ(t.classify(124, 80, 190), Orange);   // the next cell: weight 0.5
  EXPECT_EQ(t.classify(120, 88, 194), Unclassified);  // sqrt(5) cells away: beyond the radius
  EXPECT_EQ(t.classify(100, 110, 100), Green);
  EXPECT_EQ(t.classify(250, 128, 128), Unclassified);
  // Falloff: a neighbour weighs falloff^distance of the sample.
  const int cell = ColourTable::index(124, 80, 190), own = ColourTable::index(120, 80, 190);
  EXPECT_FLOAT_EQ(k.weight(cell, Orange), 0.5f);
  EXPECT_FLOAT_EQ(k.weight(own, Orange), 1.0f);
}

TEST(ColourKernel, HeavierClassWinsACell) {
  ColourKernel k(1.0f, 0.5f);
  k.addSample(100, 100, 100, Red);
  k.addSample(104, 100, 100, Orange, 3);  // neighbour cell, three samples
  const ColourTable t = k.compile();
  EXPECT_EQ(t.classify(100, 100, 100), Orange);  // 3 * 0.5 > 1
  EXPECT_THROW(k.addSample(1, 2, 3, Background), std::invalid_argument);
  EXPECT_THROW(k.addSample(300, 2, 3, Red), std::invalid_argument);
}

TEST(ColourTable, WordIndexMatchesChannels) {
  for (std::uint32_t y : {0u, 37u, 255u})
    for (std::uint32_t u : {0u, 128u, 255u})
      for (std::uint32_t v : {3u, 200u}) {
        const std::uint32_t w = y | u << 8 | 77u << 16 | v << 24;
        EXPECT_EQ(ColourTable::indexOfWord(w), static_cast<std::uint32_t>(ColourTable::index(static_cast<int>(y), static_cast<int>(u), static_cast<int>(v))));
      }
}

// The lookup order is (Y, V, U) in memory (one multiply gathers V and U, ColourTable.hpp) but
// (Y, U, V) in files: every channel value, and every other byte of the word ignored.
TEST(ColourTable, WordIndexMatchesChannelsEverywhere) {
  for (std::uint32_t u = 0; u < 256; ++u)
    for (std::uint32_t v = 0; v < 256; ++v) {
      const std::uint32_t y = (u * 7 + v * 13) & 0xFF, junk = (u ^ v) & 0xFF;
      const std::uint32_t w = y | u << 8 | junk << 16 | v << 24;
      ASSERT_EQ(ColourTable::indexOfWord(w), static_cast<std::uint32_t>(ColourTable::index(static_cast<int>(y), static_cast<int>(u), static_cast<int>(v))))
          << y << " " << u << " " << v;
    }
  // The file's cell of (y, u, v) is (y>>2)<<12 | (u>>2)<<6 | v>>2.
  EXPECT_EQ(ColourTable::fileIndexToCell(5 << 12 | 17 << 6 | 40), ColourTable::index(5 << 2, 17 << 2, 40 << 2));
  for (int j = 0; j < ColourTable::SIZE; j += 97) EXPECT_EQ(ColourTable::fileIndexToCell(ColourTable::fileIndexToCell(j)), j);
}

// A cell written through the file's (Y, U, V) order comes back as the same colour.
TEST(ColourTable, FileKeepsTheYuvOrder) {
  ColourTable t;
  t.cells()[ColourTable::index(200, 16, 240)] = Orange;
  const std::string s = t.serialise();
  const std::size_t cellsAt = s.size() - static_cast<std::size_t>(ColourTable::SIZE);
  EXPECT_EQ(s[cellsAt + static_cast<std::size_t>(50 << 12 | 4 << 6 | 60)], static_cast<char>(Orange));
  EXPECT_EQ(ColourTable::parse(s, "t").classify(200, 16, 240), Orange);
  EXPECT_EQ(ColourTable::parse(s, "t").classify(200, 240, 16), Unclassified);
}

TEST(ColourTable, RoundTripsAndRejectsBadFiles) {
  ColourKernel k;
  k.addSample(140, 80, 190, Orange);
  const ColourTable t = k.compile();
  const std::string s = t.serialise();
  const ColourTable back = ColourTable::parse(s, "t.ctable");
  EXPECT_EQ(back.classify(140, 80, 190), Orange);
  EXPECT_EQ(0, std::memcmp(back.cells(), t.cells(), ColourTable::SIZE));

  EXPECT_NE(errorOf("hello\n").find("not a colour table"), std::string::npos);
  std::string v2 = s;
  v2.replace(0, 15, "RSCOLOURTABLE 2");
  EXPECT_NE(errorOf(v2).find("format version"), std::string::npos);
  EXPECT_NE(errorOf(s.substr(0, s.size() - 1)).find("cell bytes"), std::string::npos);
  std::string corrupt = s;
  corrupt[corrupt.size() - 10] = static_cast<char>(Green);
  EXPECT_NE(errorOf(corrupt).find("checksum"), std::string::npos);
  std::string range = s;
  range[range.size() - 10] = 42;
  EXPECT_NE(errorOf(range).find("holds class 42"), std::string::npos);
  // §4.9 Background is the body in the saliency image, never a table class (the scan's
  // histograms count the eight classes below it).
  std::string body = s;
  body[body.size() - 10] = static_cast<char>(Background);
  EXPECT_NE(errorOf(body).find("holds class background"), std::string::npos);
  std::string names = s;
  names.replace(names.find("green"), 5, "grean");
  EXPECT_NE(errorOf(names).find("colour classes"), std::string::npos);
  EXPECT_THROW(ColourTable::load("/nonexistent/x.ctable"), std::runtime_error);
}

TEST(ColourKernel, FileRoundTripsAndNamesTheBadLine) {
  ColourKernel k(2.5f, 0.6f);
  k.addSample(140, 80, 190, Orange);
  k.addSample(100, 110, 100, Green, 2);
  const ColourKernel back = ColourKernel::parse(k.serialise(), "k.kernel");
  EXPECT_FLOAT_EQ(back.radius(), 2.5f);
  EXPECT_FLOAT_EQ(back.falloff(), 0.6f);
  const int cell = ColourTable::index(100, 110, 100);
  EXPECT_NEAR(back.weight(cell, Green), 2.0f, 1e-5f);
  EXPECT_EQ(0, std::memcmp(back.compile().cells(), k.compile().cells(), ColourTable::SIZE));

  const std::string good = k.serialise();
  EXPECT_NE(kernelErrorOf("RSKERNEL 9\n").find("format version"), std::string::npos);
  std::string badRadius = good;
  badRadius.replace(badRadius.find("radius 2.5"), 10, "radius 99");
  EXPECT_NE(kernelErrorOf(badRadius).find("k.kernel:3"), std::string::npos);
  std::string badColour = good;
  badColour.replace(badColour.find(" orange ", badColour.find("\ncells")), 8, " purple ");
  EXPECT_NE(kernelErrorOf(badColour).find("\"purple\" is not a trainable colour"), std::string::npos);
  EXPECT_NE(kernelErrorOf(good.substr(0, good.size() / 2)).find("k.kernel:"), std::string::npos);
}
