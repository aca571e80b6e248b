#include "perception/localisation/FieldLineMap.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

#include "types/FieldGeometry.hpp"

namespace loc {

namespace {

float segmentSqDistance(float px, float py, const field::LineSegment& s) {
  const float dx = s.x2 - s.x1, dy = s.y2 - s.y1, len2 = dx * dx + dy * dy;
  float t = len2 > 0 ? ((px - s.x1) * dx + (py - s.y1) * dy) / len2 : 0;
  t = std::clamp(t, 0.0f, 1.0f);
  const float ex = s.x1 + t * dx - px, ey = s.y1 + t * dy - py;
  return ex * ex + ey * ey;
}

}  // namespace

FieldLineMap::FieldLineMap(float halfX, float halfY, float clipMm)
    : halfX_(halfX), halfY_(halfY), clipSq_(clipMm * clipMm), unit_(clipSq_ / 65535.0f),
      cols_(static_cast<int>(std::ceil(2 * halfX / CELL_MM))),
      rows_(static_cast<int>(std::ceil(2 * halfY / CELL_MM))),
      cells_(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_)) {
  const auto segments = field::lineSegments();
  const float r = field::CENTER_CIRCLE_RADIUS;
  for (int row = 0; row < rows_; ++row) {
    const float y = -halfY_ + (static_cast<float>(row) + 0.5f) * CELL_MM;
    for (int col = 0; col < cols_; ++col) {
      const float x = -halfX_ + (static_cast<float>(col) + 0.5f) * CELL_MM;
      const float circle = std::hypot(x - field::CENTER_CIRCLE_CENTRE.x, y - field::CENTER_CIRCLE_CENTRE.y) - r;
      float best = circle * circle;
      for (const field::LineSegment& s : segments) best = std::min(best, segmentSqDistance(x, y, s));
      cells_[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(col)] =
          static_cast<std::uint16_t>(std::lround(std::min(best, clipSq_) / unit_));
    }
  }
}

std::shared_ptr<const FieldLineMap> FieldLineMap::shared(float halfX, float halfY, float clipMm) {
  static std::mutex mutex;
  static std::map<std::tuple<float, float, float>, std::shared_ptr<const FieldLineMap>> maps;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& m = maps[{halfX, halfY, clipMm}];
  if (!m) m = std::make_shared<const FieldLineMap>(halfX, halfY, clipMm);
  return m;
}

}  // namespace loc
