// §4.11 the region builder: vertical runs of non-green saliency pixels below the field edge
// (§4.11.1 run rules), joined to the regions of the previous column in constant time (the
// sorted previous-column array of the report's pseudocode), merged when one run touches two
// regions, then classified as ball, robot (grouped into robot regions) or field line
// (§4.11.2). Fixed-size arrays only ([C] MAX_NUM_REGIONS 200, MAX_NUM_ROBOT_REGIONS 20).
#pragma once

#include <array>
#include <cstdint>

#include "perception/vision/FieldEdge.hpp"
#include "perception/vision/Saliency.hpp"
#include "perception/vision/VisionParams.hpp"

namespace vision {

struct Run {
  std::int16_t x = 0, startY = 0, endY = 0;  // saliency pixels, inclusive
  std::int16_t next = -1;                    // the region's next run
  bool fieldEdge = false;                    // started at the field edge
  int length() const { return endY - startY + 1; }
};

enum class RegionType : std::uint8_t { Unknown, Ball, Robot, FieldLine, Deleted };

struct Region {
  std::array<std::uint16_t, NUM_COLOURS> count{};
  std::int16_t minX = 0, maxX = 0, minY = 0, maxY = 0;
  std::int16_t robotMinX = 0, robotMaxX = -1, robotMinY = 0, robotMaxY = -1;  // robot colours
  std::int16_t numFieldEdgeRuns = 0, numRuns = 0;
  std::int32_t totalLength = 0;  // pixels
  std::int16_t rightMostRobotX = -1;
  std::int16_t firstRun = -1, lastRun = -1;
  std::int16_t robot = -1;       // the robot region it joined
  RegionType type = RegionType::Unknown;
  bool deleted = false;

  int width() const { return maxX - minX + 1; }
  int height() const { return maxY - minY + 1; }
  float averageRun() const { return numRuns ? static_cast<float>(totalLength) / numRuns : 0; }
  bool hasOrange() const { return count[Orange] > 0; }
  int robotPixels() const { return count[Red] + count[Blue]; }
};

struct RobotRegion {
  std::int16_t minX = 0, maxX = 0, minY = 0, maxY = 0;
  std::int16_t robotMinX = 0, robotMaxX = -1, robotMinY = 0, robotMaxY = -1;
  std::array<std::uint16_t, NUM_COLOURS> count{};
  std::int16_t numFieldEdgeRuns = 0;
  bool deleted = false;
  int width() const { return maxX - minX + 1; }
  int height() const { return maxY - minY + 1; }
};

struct RegionResult {
  static constexpr int MAX_REGIONS = 200;       // [C] MAX_NUM_REGIONS
  static constexpr int MAX_RUNS = 4000;
  static constexpr int MAX_ROBOT_REGIONS = 20;  // [C] MAX_NUM_ROBOT_REGIONS
  int numRegions = 0, numRuns = 0, numRobotRegions = 0;
  std::array<Region, MAX_REGIONS> regions;
  std::array<Run, MAX_RUNS> runs;
  std::array<RobotRegion, MAX_ROBOT_REGIONS> robots;
  std::array<std::int16_t, MAX_REGIONS> parent{};  // merged regions point at their survivor
};

class RegionBuilder {
 public:
  void build(const Saliency& s, const FieldEdgeResult& edge, const VisionParams& p,
             RegionResult& out);

  struct RunInfo;  // a finished run, as the join rules see it (RegionBuilder.cpp)

 private:
  int scanColumn(const Saliency& s, int x, int start, const VisionParams& p, RegionResult& r, int nPrev);
  void joinRun(RegionResult& r, const RunInfo& ri, const VisionParams& p, int nPrev, int& searchFrom, int& nCur);
  void addRun(RegionResult& r, int regionIndex, const Run& run, int robotLo, int robotHi,
              const std::uint16_t* counts);
  int find(RegionResult& r, int i);
  int merge(RegionResult& r, int a, int b);
  void classify(const Saliency& s, const VisionParams& p, RegionResult& r);

  // The previous and current column's runs (region index, y range), sorted by start y.
  struct ColumnRun {
    std::int16_t region, startY, endY;
  };
  std::array<ColumnRun, MAX_SAL_ROWS> bufA_{}, bufB_{};
  ColumnRun* prev_ = bufA_.data();
  ColumnRun* cur_ = bufB_.data();
};

}  // namespace vision
