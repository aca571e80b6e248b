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

  // In memory the cells are in (Y, V, U) order, not the file's (Y, U, V): from a YUYV word
  // (Y in bits 0-7, U in 8-15, V in 24-31) one multiply gathers V>>2 and U>>2 side by side,
  // (w & 0xFC00FC00) * 0x401 puts U's copy in bits 20-25 under V's 26-31 with no carries,
  // so indexOfWord takes 6 operations where the (Y, U, V) order took 9, on each of the 19,200
  // saliency pixels of a frame (§4.9; callgrind: the scan went from 20 to 17 instructions a
  // pixel). The file order is kept; load and save permute.
  static int index(int y, int u, int v) {
    return (y >> 2) << (2 * BITS) | (v >> 2) << BITS | (u >> 2);
  }
  // The cell index from a word with Y in bits 0-7, U in 8-15 and V in 24-31 (YuvImage::yuyvWord
  // and the saliency scan's 32-bit loads).
  static std::uint32_t indexOfWord(std::uint32_t w) {
    std::uint32_t gather = 0x401u;
#if defined(__GNUC__)
    // Hide the constant: GCC would split the multiply into a copy, a shift and an add.
    __asm__("" : "+r"(gather));
#endif
    return (w & 0xFCu) << 10 | ((w & 0xFC00FC00u) * gather) >> 20;
  }
  // The in-memory cell of the file's cell j (and, the permutation being its own inverse, the
  // file's cell of an in-memory one): U and V swapped.
  static int fileIndexToCell(int j) {
    constexpr int M = (1 << BITS) - 1;
    return (j & (M << (2 * BITS))) | (j & M) << BITS | (j >> BITS & M);
  }
  Colour classify(int y, int u, int v) const { return static_cast<Colour>(cells_[index(y, u, v)]); }
  Colour classifyWord(std::uint32_t w) const { return static_cast<Colour>(cells_[indexOfWord(w)]); }
  // In memory (lookup) order: cell index(y, u, v) classifies (y, u, v).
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
