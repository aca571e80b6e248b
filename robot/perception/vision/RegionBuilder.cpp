#include "perception/vision/RegionBuilder.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

namespace vision {

namespace {

constexpr std::int16_t I16(int v) { return static_cast<std::int16_t>(v); }

bool startsRun(std::uint8_t c) { return c == Orange || c == White || c == Red || c == Blue; }

// The first row from y on that is not green (or `rows`). Eight saliency pixels at a time:
// a column is mostly field, and byte by byte this loop was a tenth of the pipeline's
// instructions (callgrind). The column array holds MAX_SAL_ROWS bytes, so whole words are
// read only below `rows`.
int skipGreen(const std::uint8_t* col, int y, int rows) {
  if constexpr (std::endian::native == std::endian::little) {
    constexpr std::uint64_t GREENS = 0x0101010101010101ull * Green;
    for (; y + 8 <= rows; y += 8) {
      std::uint64_t w;
      std::memcpy(&w, col + y, 8);
      if (const std::uint64_t d = w ^ GREENS) return y + std::countr_zero(d) / 8;
    }
    // The last rows as one more word, the bytes past `rows` masked off (the column array
    // is MAX_SAL_ROWS long).
    if (y < rows && y + 8 <= MAX_SAL_ROWS) {
      std::uint64_t w;
      std::memcpy(&w, col + y, 8);
      const std::uint64_t d = (w ^ GREENS) & (~0ull >> (8 * (8 - (rows - y))));
      return d ? y + std::countr_zero(d) / 8 : rows;
    }
  }
  while (y < rows && col[y] == Green) ++y;
  return y;
}

// Adds the nine 16-bit colour counters as two 64-bit words of four lanes and one more: the
// loop of nine was a fifth of the region builder's instructions. A lane never carries into
// the next: a region holds at most the 19,200 saliency pixels of a 640x480 frame.
void addCounts(std::uint16_t* to, const std::uint16_t* from) {
  static_assert(NUM_COLOURS == 9);
  std::uint64_t a[2], b[2];
  std::memcpy(a, to, 16);
  std::memcpy(b, from, 16);
  a[0] += b[0];
  a[1] += b[1];
  std::memcpy(to, a, 16);
  to[8] = static_cast<std::uint16_t>(to[8] + from[8]);
}

}  // namespace

// Everything the join rules need to know about a finished run.
struct RegionBuilder::RunInfo {
  Run run;
  std::uint16_t count[NUM_COLOURS];
  int robotLo, robotHi;  // y range of its robot-coloured pixels (lo > hi: none)
  bool orange() const { return count[Orange] > 0; }
  bool robot() const { return count[Red] + count[Blue] > 0; }
};

namespace {

// §4.11.1 the join rules: may run `ri` join region `g` of the previous column?
bool canJoin(const Region& g, const RegionBuilder::RunInfo& ri, const VisionParams& p) {
  if (g.hasOrange() != ri.orange()) return false;  // balls apart from lines and robots
  const int gap = ri.run.fieldEdge ? p.joinGapOnFieldEdge : p.joinGap;
  const bool regRobot = g.robotPixels() > 0;
  if (ri.robot() && !regRobot && g.width() >= gap) return false;
  if (!ri.robot() && regRobot && ri.run.x - g.rightMostRobotX >= gap) return false;
  if (!ri.orange()) {
    // Run length within 1/2..2x of the region's average. Not for ball regions: a circle's
    // runs grow from its rim to its middle.
    const float avg = g.averageRun(), len = static_cast<float>(ri.run.length());
    if (len * p.runLengthRatio < avg || len > avg * p.runLengthRatio) return false;
  }
  return true;
}

}  // namespace

int RegionBuilder::find(RegionResult& r, int i) {
  while (r.parent[static_cast<std::size_t>(i)] != i) {
    const int p = r.parent[static_cast<std::size_t>(i)];
    r.parent[static_cast<std::size_t>(i)] = r.parent[static_cast<std::size_t>(p)];
    i = p;
  }
  return i;
}

void RegionBuilder::addRun(RegionResult& r, int ri, const Run& run, int robotLo, int robotHi,
                           const std::uint16_t* counts) {
  Region& g = r.regions[static_cast<std::size_t>(ri)];
  const int runIndex = r.numRuns++;
  r.runs[static_cast<std::size_t>(runIndex)] = run;
  r.runs[static_cast<std::size_t>(runIndex)].next = -1;
  if (g.numRuns == 0) {
    g.minX = g.maxX = run.x;
    g.minY = run.startY;
    g.maxY = run.endY;
    g.firstRun = I16(runIndex);
  } else {
    g.minX = std::min(g.minX, run.x);
    g.maxX = std::max(g.maxX, run.x);
    g.minY = std::min(g.minY, run.startY);
    g.maxY = std::max(g.maxY, run.endY);
    r.runs[static_cast<std::size_t>(g.lastRun)].next = I16(runIndex);
  }
  g.lastRun = I16(runIndex);
  addCounts(g.count.data(), counts);
  if (robotLo <= robotHi) {
    if (g.robotMaxX < 0) {
      g.robotMinX = g.robotMaxX = run.x;
      g.robotMinY = I16(robotLo);
      g.robotMaxY = I16(robotHi);
    } else {
      g.robotMinX = std::min<std::int16_t>(g.robotMinX, run.x);
      g.robotMaxX = std::max<std::int16_t>(g.robotMaxX, run.x);
      g.robotMinY = std::min<std::int16_t>(g.robotMinY, I16(robotLo));
      g.robotMaxY = std::max<std::int16_t>(g.robotMaxY, I16(robotHi));
    }
    g.rightMostRobotX = run.x;
  }
  g.numFieldEdgeRuns = I16(g.numFieldEdgeRuns + run.fieldEdge);
  ++g.numRuns;
  g.totalLength += run.length();
}

// §4.11.1: the region without the left-most run is folded into the other and marked deleted
// (never removed: the array stays sorted by left-most run).
int RegionBuilder::merge(RegionResult& r, int a, int b) {
  Region& A0 = r.regions[static_cast<std::size_t>(a)];
  Region& B0 = r.regions[static_cast<std::size_t>(b)];
  const bool aKeeps = A0.minX < B0.minX || (A0.minX == B0.minX && a < b);
  const int keep = aKeeps ? a : b, gone = aKeeps ? b : a;
  Region& K = r.regions[static_cast<std::size_t>(keep)];
  Region& G = r.regions[static_cast<std::size_t>(gone)];
  addCounts(K.count.data(), G.count.data());
  K.minX = std::min(K.minX, G.minX);
  K.maxX = std::max(K.maxX, G.maxX);
  K.minY = std::min(K.minY, G.minY);
  K.maxY = std::max(K.maxY, G.maxY);
  if (G.robotMaxX >= 0) {
    if (K.robotMaxX < 0) {
      K.robotMinX = G.robotMinX, K.robotMaxX = G.robotMaxX, K.robotMinY = G.robotMinY, K.robotMaxY = G.robotMaxY;
    } else {
      K.robotMinX = std::min(K.robotMinX, G.robotMinX);
      K.robotMaxX = std::max(K.robotMaxX, G.robotMaxX);
      K.robotMinY = std::min(K.robotMinY, G.robotMinY);
      K.robotMaxY = std::max(K.robotMaxY, G.robotMaxY);
    }
  }
  K.rightMostRobotX = std::max(K.rightMostRobotX, G.rightMostRobotX);
  K.numFieldEdgeRuns = I16(K.numFieldEdgeRuns + G.numFieldEdgeRuns);
  K.numRuns = I16(K.numRuns + G.numRuns);
  K.totalLength += G.totalLength;
  // Splice the run lists; the run order within a region does not matter to the users.
  r.runs[static_cast<std::size_t>(K.lastRun)].next = G.firstRun;
  K.lastRun = G.lastRun;
  G.deleted = true;
  G.type = RegionType::Deleted;
  r.parent[static_cast<std::size_t>(gone)] = I16(keep);
  return keep;
}

// A finished run: joined to the region of the previous column's runs it overlaps (the
// constant-time join of §4.11.1: that column's runs sorted by start y, searched from
// `searchFrom`), merging regions it joins, or a new region; then listed for the next column.
void RegionBuilder::joinRun(RegionResult& r, const RunInfo& ri, const VisionParams& p, int nPrev, int& searchFrom,
                            int& nCur) {
  const Run& run = ri.run;
  if (run.endY < run.startY) return;
  const int len = run.length();
  if (ri.count[Unclassified] == len && len < p.minUnclassifiedRun) return;  // edge jitter
  // The constant-time join: the previous column's runs sorted by start y.
  int joined = -1;
  for (int i = searchFrom; i < nPrev; ++i) {
    const ColumnRun& pr = prev_[i];
    if (pr.endY < run.startY) {
      if (i == searchFrom) ++searchFrom;  // above this run, so above every later one too
      continue;
    }
    if (pr.startY > run.endY) break;
    const int g = find(r, pr.region);
    if (g == joined) continue;
    if (!canJoin(r.regions[static_cast<std::size_t>(g)], ri, p)) continue;
    if (joined < 0) {
      if (r.numRuns >= RegionResult::MAX_RUNS) return;
      addRun(r, g, run, ri.robotLo, ri.robotHi, ri.count);
      joined = g;
    } else {
      joined = merge(r, joined, g);
    }
  }
  if (joined < 0) {
    if (r.numRegions >= RegionResult::MAX_REGIONS || r.numRuns >= RegionResult::MAX_RUNS) return;
    joined = r.numRegions++;
    r.regions[static_cast<std::size_t>(joined)] = Region{};
    r.parent[static_cast<std::size_t>(joined)] = I16(joined);
    addRun(r, joined, run, ri.robotLo, ri.robotHi, ri.count);
  }
  cur_[nCur++] = {I16(joined), run.startY, run.endY};
}

// One saliency column from `start` down (§4.11.1 the run rules), each finished run joined;
// returns how many runs it lists in cur_ for the next column.
int RegionBuilder::scanColumn(const Saliency& s, int x, int start, const VisionParams& p, RegionResult& r,
                              int nPrev) {
  const int rows = s.rows;
  const std::uint8_t* col = s.column(x);
  int nCur = 0, searchFrom = 0;
  auto finish = [&](const RunInfo& ri) { joinRun(r, ri, p, nPrev, searchFrom, nCur); };

  // §4.11.1 the run rules.
  bool inRun = false, orangeRun = false;
  int greens = 0, unclassified = 0;
  RunInfo ri{};
  // The open run's colour counts and robot-colour rows live in registers, copied into `ri`
  // when it ends: counted in ri (memory) every pixel waited on the previous pixel's store to
  // the same counter and to robotLo (a sampling profile put a fifth of the builder's samples
  // on that load). A class a byte, as in the saliency scan (§4.9): a run holds at most
  // MAX_SAL_ROWS pixels and never Background (it ends there), so eight bytes hold them all.
  // 6% more instructions (211k to 224k a frame, callgrind: the unpacking), but the stage went
  // from 17.7-18.4 to 17.0-17.5 us median (vision_bench, five alternating runs).
  static constexpr std::array<std::uint64_t, Background> INC = {
      1ull << 0, 1ull << 8, 1ull << 16, 1ull << 24, 1ull << 32, 1ull << 40, 1ull << 48, 1ull << 56};
  static_assert(Background == 8 && MAX_SAL_ROWS <= 255, "one byte a class in a 64-bit word");
  std::uint64_t packed = 0;
  int robotLo = rows, robotHi = -1;
  // Ends the open run: its counts into ri, less `trail` pixels of class k.
  auto unpack = [&](Colour k, int trail) {
    const std::uint64_t w = packed - INC[k] * static_cast<std::uint64_t>(trail);
    if constexpr (std::endian::native == std::endian::little) {
      // Bytes to 16-bit lanes, four at a time, without a loop.
      auto spread = [](std::uint64_t b) {
        b = (b | b << 16) & 0x0000FFFF0000FFFFull;
        return (b | b << 8) & 0x00FF00FF00FF00FFull;
      };
      const std::uint64_t lanes[2] = {spread(w & 0xFFFFFFFFull), spread(w >> 32)};
      std::memcpy(ri.count, lanes, sizeof lanes);
    } else {
      for (int c = 0; c < Background; ++c) ri.count[c] = static_cast<std::uint16_t>(w >> (8 * c) & 0xFF);
    }
    ri.count[Background] = 0;
    ri.robotLo = robotLo;
    ri.robotHi = robotHi;
  };
  int y = start;
  for (; y < rows; ++y) {
    if (!inRun) y = skipGreen(col, y, rows);  // most of a column is field
    if (y >= rows) break;
    const std::uint8_t c = col[y];
    if (c == Background) break;
    if (inRun) {
      // Branch-free: inside a run the colours alternate unpredictably (JPEG noise, single
      // greens), and mispredicted branches here were most of this stage's time (callgrind
      // --branch-sim: ~2000 a frame).
      auto add = [&](std::uint8_t k) {
        packed += INC[k];
        const bool robot = k == Red || k == Blue;
        robotLo = std::min(robotLo, robot ? y : robotLo);
        robotHi = std::max(robotHi, robot ? y : robotHi);
      };
      // Ends the run at endY, dropping its `trail` trailing pixels of colour `k`.
      auto endAt = [&](int endY, Colour k, int trail) {
        ri.run.endY = I16(endY);
        unpack(k, trail);
        inRun = false;
        finish(ri);
      };
      if (orangeRun) {
        // An orange run ends on green, white or a robot colour, or a few unclassified.
        if (c == Green || c == White || c == Red || c == Blue) {
          endAt(y - 1 - unclassified, Unclassified, unclassified);  // c may start a run
        } else {
          add(c);
          unclassified = (unclassified + 1) & -static_cast<int>(c == Unclassified);
          if (unclassified >= p.unclassifiedRunEnd) endAt(y - unclassified, Unclassified, unclassified);
          continue;
        }
      } else {
        // Any other run ends on orange or on more than one green in a row.
        if (c == Orange) {
          endAt(y - 1 - greens, Green, greens);  // the orange starts a ball run
        } else if (c != Green && y + 8 <= rows) {
          // A stretch of one colour (a line's or a robot's white, a band) at once: each of its
          // pixels would add itself and clear `greens`, nothing else. Pixel by pixel the runs
          // cost ~20 instructions a pixel (callgrind).
          std::uint64_t w;
          std::memcpy(&w, col + y, 8);
          const std::uint64_t d = w ^ (0x0101010101010101ull * c);
          const int n = !d ? 8 : std::endian::native == std::endian::little ? std::countr_zero(d) / 8 : 1;
          packed += INC[c] * static_cast<std::uint64_t>(n);
          if (c == Red || c == Blue) robotLo = std::min(robotLo, y), robotHi = std::max(robotHi, y + n - 1);
          greens = 0;
          y += n - 1;
          continue;
        } else {
          add(c);
          greens = (greens + 1) & -static_cast<int>(c == Green);
          if (greens >= 2) endAt(y - greens, Green, greens);
          continue;
        }
      }
    }
    if (startsRun(c) || (c == Unclassified && y == start)) {
      inRun = true;
      orangeRun = c == Orange;
      greens = unclassified = 0;
      ri = RunInfo{};
      ri.run.x = I16(x);
      ri.run.startY = I16(y);
      ri.run.fieldEdge = y <= start + 1;
      packed = INC[c];
      robotLo = rows;
      robotHi = -1;
      if (c == Red || c == Blue) robotLo = robotHi = y;
    }
  }
  if (inRun) {
    const int trail = orangeRun ? unclassified : greens;
    ri.run.endY = I16(y - 1 - trail);
    unpack(orangeRun ? Unclassified : Green, trail);
    finish(ri);
  }
  return nCur;
}

void RegionBuilder::build(const Saliency& s, const FieldEdgeResult& edge, const VisionParams& p,
                          RegionResult& r) {
  r.numRegions = r.numRuns = r.numRobotRegions = 0;
  int nPrev = 0;
  for (int x = 0; x < s.cols; ++x) {
    const int start = std::max(0, edge.edgeRow[static_cast<std::size_t>(x)] - p.edgeMargin);
    const int nCur = scanColumn(s, x, start, p, r, nPrev);
    std::swap(prev_, cur_);
    nPrev = nCur;
  }
  classify(s, p, r);
}

void RegionBuilder::classify(const Saliency& s, const VisionParams& p, RegionResult& r) {
  const int cols = s.cols, rows = s.rows;
  auto team = [](const Region& g) -> int {  // 0 none, 1 red, 2 blue
    if (g.robotPixels() == 0) return 0;
    return g.count[Red] >= g.count[Blue] ? 1 : 2;
  };
  auto robotTeam = [](const RobotRegion& b) -> int {
    if (b.count[Red] + b.count[Blue] == 0) return 0;
    return b.count[Red] >= b.count[Blue] ? 1 : 2;
  };
  auto addTo = [&](int k, int i) {
    RobotRegion& b = r.robots[static_cast<std::size_t>(k)];
    Region& g = r.regions[static_cast<std::size_t>(i)];
    b.minX = std::min(b.minX, g.minX), b.maxX = std::max(b.maxX, g.maxX);
    b.minY = std::min(b.minY, g.minY), b.maxY = std::max(b.maxY, g.maxY);
    if (g.robotMaxX >= 0) {
      if (b.robotMaxX < 0) {
        b.robotMinX = g.robotMinX, b.robotMaxX = g.robotMaxX, b.robotMinY = g.robotMinY, b.robotMaxY = g.robotMaxY;
      } else {
        b.robotMinX = std::min(b.robotMinX, g.robotMinX), b.robotMaxX = std::max(b.robotMaxX, g.robotMaxX);
        b.robotMinY = std::min(b.robotMinY, g.robotMinY), b.robotMaxY = std::max(b.robotMaxY, g.robotMaxY);
      }
    }
    addCounts(b.count.data(), g.count.data());
    b.numFieldEdgeRuns = I16(b.numFieldEdgeRuns + g.numFieldEdgeRuns);
    g.type = RegionType::Robot;
    g.robot = I16(k);
  };
  auto markDeletedIfNoise = [&](Region& g) {
    // §4.11.2 regions that carry no information.
    const bool tall = g.height() > g.width();
    if (g.width() < p.minRegionWidth ||
        ((g.minX == 0 || g.maxX == cols - 1) && tall && g.averageRun() * 3 > static_cast<float>(g.height())) ||
        (g.numFieldEdgeRuns > 0 && g.height() < p.minFieldEdgeRegionHeight)) {
      g.type = RegionType::Deleted;
    }
  };

  const int n = r.numRegions;
  for (int i = 0; i < n; ++i) {
    Region& g = r.regions[static_cast<std::size_t>(i)];
    if (g.deleted || g.type != RegionType::Unknown) continue;
    if (g.hasOrange()) {  // [C] BALL_CLASS_THRESH 1
      g.type = RegionType::Ball;
      continue;
    }
    const bool edgeHeavy = g.numFieldEdgeRuns * 2 > g.width() && g.averageRun() * 2 > static_cast<float>(g.height());
    if ((g.robotPixels() > 0 || edgeHeavy) && r.numRobotRegions < RegionResult::MAX_ROBOT_REGIONS) {
      const int k = r.numRobotRegions++;
      RobotRegion& b = r.robots[static_cast<std::size_t>(k)];
      b = RobotRegion{};
      b.minX = g.minX, b.maxX = g.maxX, b.minY = g.minY, b.maxY = g.maxY;
      addTo(k, i);
      for (int j = i + 1; j < n; ++j) {
        Region& h = r.regions[static_cast<std::size_t>(j)];
        if (h.deleted || h.type != RegionType::Unknown) continue;
        if (h.minX > b.maxX) break;
        if (h.hasOrange()) continue;
        const int ht = team(h), bt = robotTeam(b);
        if (ht && bt && ht != bt) break;
        const bool tall = h.height() > h.width();
        if (h.robotPixels() > 0) {
          if (h.count[Red] > 0 && h.count[Blue] == 0 && h.count[White] == 0 && h.minY > b.maxY) {
            h.type = RegionType::Deleted;  // all red below the robot: a badly classified ball
            continue;
          }
          addTo(k, j);
        } else if ((h.numFieldEdgeRuns > 1 && tall) || h.numFieldEdgeRuns * 3 > 2 * h.width() ||
                   (h.minX >= b.minX && h.maxX <= b.maxX && h.minY >= b.minY && h.maxY <= b.maxY) ||
                   (tall && h.maxY <= b.maxY + 2 && h.averageRun() * 2 > static_cast<float>(h.height()))) {
          addTo(k, j);
        }
      }
      continue;
    }
    markDeletedIfNoise(g);
  }

  // Regions starting left of a robot region and overlapping its left side (the forward pass
  // only grows robots to the right).
  for (int i = n - 1; i >= 0; --i) {
    Region& g = r.regions[static_cast<std::size_t>(i)];
    if (g.deleted || (g.type != RegionType::Unknown && g.type != RegionType::Deleted) || g.hasOrange()) continue;
    for (int k = r.numRobotRegions - 1; k >= 0; --k) {
      const RobotRegion& b = r.robots[static_cast<std::size_t>(k)];
      if (g.minX < b.minX && g.maxX + 1 >= b.minX && g.height() > g.width() &&
          (g.numFieldEdgeRuns > 0 || g.averageRun() * 2 > static_cast<float>(g.height()))) {
        addTo(k, i);
        break;
      }
    }
  }

  // Vertical field lines mistaken for robots: no robot colour, touching the bottom, narrow.
  for (int k = 0; k < r.numRobotRegions; ++k) {
    RobotRegion& b = r.robots[static_cast<std::size_t>(k)];
    if (b.count[Red] + b.count[Blue] == 0 && b.maxY >= rows - 1 && b.width() < p.verticalLineMaxWidth) {
      b.deleted = true;
      for (int i = 0; i < n; ++i) {
        Region& g = r.regions[static_cast<std::size_t>(i)];
        if (g.robot == k && g.type == RegionType::Robot) g.type = RegionType::FieldLine, g.robot = -1;
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    Region& g = r.regions[static_cast<std::size_t>(i)];
    if (!g.deleted && g.type == RegionType::Unknown) g.type = RegionType::FieldLine;
  }
}

}  // namespace vision
