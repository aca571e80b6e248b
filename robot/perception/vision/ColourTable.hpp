// §4.8 the constant-time colour lookup table the robot classifies with, compiled from a
// ColourKernel. 6 bits per channel (64^3 = 256 KiB, one byte a cell): small enough to stay in
// the L2 cache while the saliency scan (§4.9) looks up 19,200 pixels a frame, and still finer
// than the kernel's generalisation radius.
//
// File format (".ctable"), all integers little-endian:
//   line 1  "RSCOLOURTABLE 1\n"                      magic and format version
//   line 2  "bits 6 6 6\n"                           bits of Y, U, V per cell
//   line 3  "colours unclassified green ... \n"      the class names in index order
//   line 4  "fnv1a <16 hex digits>\n"                 checksum of the cell bytes
//   then 262144 cell bytes, index (Y>>2)<<12 | (U>>2)<<6 | (V>>2), each a class below
//   background (unclassified or trainable: the saliency scan counts eight classes, §4.9).
// load() names the file and what is wrong with it (magic, version, bits, names, size,
// checksum, a cell value out of range).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "perception/vision/Colour.hpp"

namespace vision {

class ColourTable {
 public:
  static constexpr int BITS = 6;
  static constexpr int SIZE = 1 << (3 * BITS);
  static constexpr int FORMAT_VERSION = 1;

  ColourTable();  // every cell Unclassified

  static int index(int y, int u, int v) {
    return (y >> 2) << (2 * BITS) | (u >> 2) << BITS | (v >> 2);
  }
  // The cell index from a word with Y in bits 0-7, U in 8-15 and V in 24-31 (YuvImage::yuyvWord
  // and the saliency scan's 32-bit loads).
  static std::uint32_t indexOfWord(std::uint32_t w) {
    return (w & 0xFCu) << 10 | (w >> 4 & 0xFC0u) | w >> 26;
  }
  Colour classify(int y, int u, int v) const { return static_cast<Colour>(cells_[index(y, u, v)]); }
  Colour classifyWord(std::uint32_t w) const { return static_cast<Colour>(cells_[indexOfWord(w)]); }
  const std::uint8_t* cells() const { return cells_.data(); }
  std::uint8_t* cells() { return cells_.data(); }

  void save(const std::string& path) const;           // throws std::runtime_error
  static ColourTable load(const std::string& path);   // throws std::runtime_error
  static ColourTable parse(const std::string& bytes, const std::string& where);
  std::string serialise() const;

 private:
  std::vector<std::uint8_t> cells_;
};

std::uint64_t fnv1a(const std::uint8_t* data, std::size_t n);

}  // namespace vision
