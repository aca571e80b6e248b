// §4.9 the saliency scan: every 4th pixel of every 4th camera row classified through the
// colour table into a 160x120 image, with x and y histograms of every colour built in the same
// pass, and the robot's own body (§4.6) marked Background. Stored column-major because every
// later stage (field edge, region builder) walks columns.
#pragma once

#include <array>
#include <cstdint>

#include "perception/kinematics/CameraGeometry.hpp"
#include "perception/vision/ColourTable.hpp"
#include "perception/vision/YuvImage.hpp"

namespace vision {

inline constexpr int SALIENCY_DENSITY = 4;  // [C] camera pixels per saliency pixel
inline constexpr int MAX_SAL_COLS = 1280 / SALIENCY_DENSITY;
inline constexpr int MAX_SAL_ROWS = 960 / SALIENCY_DENSITY;

// The per-column rows vision needs from the kinematics (§4.5, §4.6), in saliency rows.
struct SaliencyGeometry {
  int cols = 0, rows = 0;
  std::array<std::int16_t, MAX_SAL_COLS> horizon{};  // first row below the horizon (0..rows)
  std::array<std::int16_t, MAX_SAL_COLS> body{};     // first row showing the body (0..rows)
};

// Per frame, from the camera geometry (which is in the same camera pixel coordinates).
void computeSaliencyGeometry(const kinematics::CameraGeometry& g, int cols, int rows,
                             SaliencyGeometry& out);

// The classes whose histograms the later stages read: the goal colours (§4.15.1, both
// histograms) and the robot colours (the robot detector's columns, xHist). Background's are
// counted too (from the body rows, not the pixels).
inline constexpr std::array<Colour, 3> HIST_COLOURS = {Yellow, Blue, Red};

struct Saliency {
  int cols = 0, rows = 0;
  // px[x * MAX_SAL_ROWS + y]: the colour of camera pixel (4x, 4y).
  std::array<std::uint8_t, MAX_SAL_COLS * MAX_SAL_ROWS> px{};
  // Per column and per row, of the classes in HIST_COLOURS and of Background; the other
  // classes' rows stay 0 (no stage reads them, and counting every class was a third of the
  // scan's instructions).
  std::array<std::array<std::uint16_t, MAX_SAL_COLS>, NUM_COLOURS> xHist{};  // per column
  std::array<std::array<std::uint16_t, MAX_SAL_ROWS>, NUM_COLOURS> yHist{};  // per row

  const std::uint8_t* column(int x) const { return px.data() + x * MAX_SAL_ROWS; }
  Colour at(int x, int y) const { return static_cast<Colour>(px[static_cast<std::size_t>(x * MAX_SAL_ROWS + y)]); }
};

// The scan fetches the frame PREFETCH_ROWS sampled rows ahead of the row it classifies.
inline constexpr int PREFETCH_ROWS = 2;
// Requests the first PREFETCH_ROWS sampled rows from memory (the scan does too): Vision calls
// it before computing the saliency geometry so that those rows arrive meanwhile.
void prefetchSaliencyStart(const YuvImage& im);

// The scan. `im` must be valid() with width and height multiples of 4 and at most
// 4 * MAX_SAL_COLS x 4 * MAX_SAL_ROWS.
void buildSaliency(const YuvImage& im, const ColourTable& table, const SaliencyGeometry& geo,
                   Saliency& out);

}  // namespace vision
