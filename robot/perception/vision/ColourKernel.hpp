// §4.8 the weighted-kernel colour classifier (after [37]): every labelled YUV training sample
// adds weight toward its class at its own cell of YUV space and, at an exponentially decreasing
// rate, at every cell within a fixed Euclidean radius, which generalises the samples to nearby
// colours. compile() turns the weights into the constant-time ColourTable the robot uses:
// each cell takes the class of highest weight, or stays Unclassified below `minWeight`.
//
// Cells are those of the ColourTable (6 bits per channel), so the radius is in cells of 4
// grey levels. Only a workstation tool trains (the weights take 7 MiB).
//
// Kernel file format (".kernel", text, diffable):
//   RSKERNEL 1
//   bits 6 6 6
//   radius <cells> falloff <weight factor per cell of distance>
//   colours unclassified green ...          (the build's class names, in index order)
//   cells <N>
//   <cell index> <colour name> <weight>     N lines, weights > 0
// load() names the file, the line and what is wrong.
#pragma once

#include <string>
#include <vector>

#include "perception/vision/Colour.hpp"
#include "perception/vision/ColourTable.hpp"

namespace vision {

class ColourKernel {
 public:
  static constexpr int FORMAT_VERSION = 1;

  // radius in cells (0..8); falloff in (0, 1]: a neighbour at distance d gets falloff^d.
  explicit ColourKernel(float radiusCells = 2.5f, float falloff = 0.5f);

  // Adds one sample (count times); throws std::invalid_argument for an untrainable class.
  void addSample(int y, int u, int v, Colour c, float count = 1);
  // The table: per cell the heaviest class, Unclassified if its weight is below minWeight.
  ColourTable compile(float minWeight = 0.5f) const;

  float weight(int cell, Colour c) const { return w_[slot(cell, c)]; }
  float radius() const { return radius_; }
  float falloff() const { return falloff_; }
  long samples() const { return samples_; }

  std::string serialise() const;
  void save(const std::string& path) const;
  static ColourKernel parse(const std::string& text, const std::string& where);
  static ColourKernel load(const std::string& path);

 private:
  static std::size_t slot(int cell, Colour c) {
    return static_cast<std::size_t>(cell) * NUM_TRAINABLE + (c - Green);
  }
  float radius_, falloff_;
  long samples_ = 0;
  std::vector<float> w_;  // [cell][class - Green]
};

}  // namespace vision
